"""A plain RRT over the harness's pipe protocol (docs/external-planners.md), standard library only.

One JSON request per line on stdin, one JSON reply per line on stdout; exits at end of input.
Obstacles are closed sets, so touching one is a collision, as the judge decides.
"""
import itertools, json, math, random, sys, time


def seg_point_dist(a, b, p):
    dx, dy = b[0] - a[0], b[1] - a[1]
    t = ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / (dx * dx + dy * dy or 1.0)
    t = max(0.0, min(1.0, t))
    return math.hypot(a[0] + t * dx - p[0], a[1] + t * dy - p[1])


def cross(o, a, b):
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])


def segments_meet(a, b, c, d):
    if cross(c, d, a) * cross(c, d, b) < 0 and cross(a, b, c) * cross(a, b, d) < 0:
        return True  # a proper crossing; otherwise they meet only where an end touches
    return min(seg_point_dist(c, d, a), seg_point_dist(c, d, b),
               seg_point_dist(a, b, c), seg_point_dist(a, b, d)) == 0.0


def inside(poly, p):
    hit = False
    for q, r in zip(poly, poly[1:] + poly[:1]):
        if (q[1] > p[1]) != (r[1] > p[1]) and p[0] < q[0] + (p[1] - q[1]) * (r[0] - q[0]) / (r[1] - q[1]):
            hit = not hit
    return hit


def blocked(ob, a, b):
    if ob["type"] == "circle":
        return seg_point_dist(a, b, ob["center"]) <= ob["radius"]
    if ob["type"] == "rect":
        (x0, y0), (x1, y1) = ob["min"], ob["max"]
        ob = {"points": [[x0, y0], [x1, y0], [x1, y1], [x0, y1]]}
    poly = ob["points"]
    return inside(poly, a) or any(segments_meet(a, b, q, r) for q, r in zip(poly, poly[1:] + poly[:1]))


def plan(req):
    prob, par = req["problem"], req["params"]
    rng = random.Random(req["seed"])
    step, bias = par.get("step", 5.0), par.get("goal_bias", 0.1)
    lo, hi = prob["bounds"]["min"], prob["bounds"]["max"]
    start, goal, tol = prob["start"][:2], prob["goal"][:2], prob["goal_tolerance"]
    stop = time.monotonic() + req["time_limit_ms"] / 1000.0
    count = {"samples": 0, "collision_checks": 0, "iterations": 0}
    budget, cpu_start = req.get("budget", {}), time.process_time()
    events = [] if req.get("trace") else None  # the decisions, when the harness asks for them
    nodes, parent = [start], [None]

    def note(event):
        if events is not None:
            events.append(event)

    def reply(status, **rest):
        traced = {} if events is None else {"events": events}
        return {"status": status, "vertices": len(nodes), "edges": len(nodes) - 1,
                **count, **rest, **traced}

    if any(ob["type"] == "grid" for ob in prob["obstacles"]):
        return reply("failed", failure="this example does not read grid maps")

    def free(a, b):
        count["collision_checks"] += 1
        ok = all(lo[i] <= p[i] <= hi[i] for p in (a, b) for i in (0, 1)) and \
            not any(blocked(ob, a, b) for ob in prob["obstacles"])
        note({"event": "check", "shape": "segment", "from": a, "to": b, "free": ok})
        return ok

    def spent():  # the shared limit reached, if one is: stop at the first, as the harness's do
        for key in ("iterations", "samples", "collision_checks"):
            if key in budget and count[key] >= budget[key]:
                return key
        cpu_ms = (time.process_time() - cpu_start) * 1000.0
        return "cpu_time" if "time_ms" in budget and cpu_ms >= budget["time_ms"] else None

    note({"event": "vertex", "id": 0, "at": start})
    # Under a shared budget the planner's own cap is off, as the harness's planners' are.
    own_cap = par.get("max_iterations", None if budget else 5000)
    for it in itertools.count() if own_cap is None else range(own_cap):
        if time.monotonic() > stop:
            return reply("failed", failure="timeout")
        limit = spent()
        if limit:
            return reply("failed", failure="budget", stopped_by=limit)
        count["iterations"], count["samples"] = it + 1, count["samples"] + 1
        s = goal if rng.random() < bias else [rng.uniform(lo[0], hi[0]), rng.uniform(lo[1], hi[1])]
        note({"event": "sample", "at": s})
        near = min(range(len(nodes)), key=lambda i: (nodes[i][0] - s[0]) ** 2 + (nodes[i][1] - s[1]) ** 2)
        n = nodes[near]
        d = math.hypot(s[0] - n[0], s[1] - n[1])
        new = s if d <= step else [n[0] + (s[0] - n[0]) * step / d, n[1] + (s[1] - n[1]) * step / d]
        if not free(n, new):
            continue
        nodes.append(new)
        parent.append(near)
        note({"event": "vertex", "id": len(nodes) - 1, "at": new})
        note({"event": "edge", "from": near, "to": len(nodes) - 1, "kind": "connection"})
        if math.hypot(new[0] - goal[0], new[1] - goal[1]) <= tol:
            path, i = [], len(nodes) - 1
            while i is not None:
                path.append(nodes[i])
                i = parent[i]
            path.reverse()
            cost = sum(math.dist(a, b) for a, b in zip(path, path[1:]))
            note({"event": "path", "points": path, "cost": cost})
            return reply("solved", path=path)
    return reply("failed", failure="budget")


for line in sys.stdin:
    print(json.dumps(plan(json.loads(line))), flush=True)
