"""Read our OMPL benchmark logs with OMPL's own parser and check its database against trials.csv.

Usage: ompl_check.py PARSER DB RESULTS_DIR LOG...

PARSER is ompl/_benchmark_statistics.py from the `ompl` wheel (the code behind
ompl_benchmark_statistics.py), loaded by path so the bindings are not needed. Its
readBenchmarkLog builds the SQLite database DB from the logs; the check then requires one row of
`runs` per trial of RESULTS_DIR/trials.csv, with our CPU time in seconds, our path length for a
solved trial, our judge's verdict and our collision checks, and one row of `progress` per row of
RESULTS_DIR/convergence.csv, with its best cost, iteration and elapsed time.
"""

import csv
import importlib.util
import math
import re
import sqlite3
import sys


def ompl_name(label):
    """A label as the export names it: anything but letters, digits, - and _ made _."""
    return re.sub(r"[^A-Za-z0-9_-]", "_", label)


def close(a, b):
    return math.isclose(float(a), float(b), rel_tol=1e-12, abs_tol=1e-15)


def compare(run, trial):
    where = f"{trial['scenario']} {trial['planner']} trial {trial['trial']}"
    _, _, time, solved, length, correct, checks, states = run
    problems = []
    if not close(time, float(trial["cpu_us"] or trial["wall_us"]) / 1e6):
        problems.append(f"{where}: time {time} against cpu_us {trial['cpu_us']}")
    if bool(solved) != (trial["status"] == "solved"):
        problems.append(f"{where}: solved {solved} against status {trial['status']}")
    if trial["status"] == "solved" and not close(length, trial["path_length"]):
        problems.append(f"{where}: solution length {length} against {trial['path_length']}")
    if bool(correct) != (trial["valid"] == "true"):
        problems.append(f"{where}: correct solution {correct} against valid {trial['valid']}")
    if int(checks) != int(trial["collision_checks"]) or int(states) != int(trial["vertices"]):
        problems.append(f"{where}: counts {checks}, {states} differ")
    return problems


def compare_progress(conn, results):
    """The progress table against convergence.csv, improvement by improvement."""
    try:
        with open(f"{results}/convergence.csv", newline="") as f:
            traces = list(csv.DictReader(f))
    except FileNotFoundError:
        traces = []
    runs = conn.execute(
        "SELECT r.id, e.name, p.name FROM runs r JOIN experiments e ON r.experimentid = e.id"
        " JOIN plannerConfigs p ON r.plannerid = p.id ORDER BY r.id"
    ).fetchall()
    trial_of, seen = {}, {}
    for run_id, experiment, planner in runs:
        trial_of[run_id] = (experiment, planner, seen.get((experiment, planner), 0))
        seen[(experiment, planner)] = seen.get((experiment, planner), 0) + 1
    logged = {}
    for run_id, cost, iteration, time in conn.execute(
        "SELECT runid, best_cost, iterations, time FROM progress ORDER BY runid, rowid"
    ) if traces else []:
        logged.setdefault(trial_of[run_id], []).append((cost, iteration, time))
    ours = {}
    for t in traces:
        key = (ompl_name(t["scenario"]), ompl_name(t["planner"]), int(t["trial"]))
        ours.setdefault(key, []).append(t)
    problems = []
    if sum(map(len, logged.values())) != len(traces):
        problems.append(f"{sum(map(len, logged.values()))} progress rows, {len(traces)} in "
                        "convergence.csv")
    for key, rows in ours.items():
        for (cost, iteration, time), t in zip(logged.get(key, []), rows):
            if not close(cost, t["cost"]) or int(iteration) != int(t["iteration"]):
                problems.append(f"{key}: progress {cost}, {iteration} against {t['cost']}, "
                                f"{t['iteration']}")
            if t.get("elapsed_us") and not close(time, float(t["elapsed_us"]) / 1e6):
                problems.append(f"{key}: progress time {time} against {t['elapsed_us']} µs")
    return problems


def main():
    parser_file, db, results, logs = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4:]
    spec = importlib.util.spec_from_file_location("benchmark_statistics", parser_file)
    parser = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(parser)
    parser.readBenchmarkLog(db, logs, False)

    with open(f"{results}/trials.csv", newline="") as f:
        trials = list(csv.DictReader(f))
    conn = sqlite3.connect(db)
    rows = conn.execute(
        "SELECT e.name, p.name, r.time, r.solved, r.solution_length, r.correct_solution,"
        " r.collision_checks, r.graph_states FROM runs r"
        " JOIN experiments e ON r.experimentid = e.id"
        " JOIN plannerConfigs p ON r.plannerid = p.id ORDER BY r.id"
    ).fetchall()
    problems = []
    if len(rows) != len(trials):
        problems.append(f"{len(rows)} runs in the database, {len(trials)} trials in trials.csv")
    # Runs of one (scenario, planner) come in trial order; logs may be read in any order.
    runs, expected = {}, {}
    for run in rows:
        runs.setdefault((run[0], run[1]), []).append(run)
    for trial in trials:
        key = (ompl_name(trial["scenario"]), ompl_name(trial["planner"]))
        expected.setdefault(key, []).append(trial)
    if sorted(runs) != sorted(expected):
        problems.append(f"pairs differ: {sorted(runs)} against {sorted(expected)}")
    for key, group in expected.items():
        for run, trial in zip(runs.get(key, []), group):
            problems += compare(run, trial)
    problems += compare_progress(conn, results)
    for p in problems[:20]:
        print(p)
    if problems:
        sys.exit(1)
    progress = conn.execute("SELECT COUNT(*) FROM progress").fetchone()[0]
    print(f"{results}: OMPL's parser read {len(rows)} runs, each matching its trial, and "
          f"{progress} progress rows, each matching its improvement")


if __name__ == "__main__":
    main()
