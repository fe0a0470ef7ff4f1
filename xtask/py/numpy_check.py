"""Check summary.csv against numpy: for every (scenario, planner, metric) row, recompute n,
mean, median, quartiles and extremes from trials.csv with numpy and compare; and check
comparisons.csv's Holm-adjusted p-values (`p_holm`, every test of the report one family)
against statsmodels' multipletests(method="holm") on its `p_value` column.

Which trials a metric covers is written here from its definition (docs/formats.md), not
taken from the harness: path metrics over valid paths (solved and accepted by the judge),
rates and every other metric over all trials. Run by `cargo xtask numpy-check DIR...`.
"""

import csv
import math
import sys

import numpy as np
from statsmodels.stats.multitest import multipletests

PATH_METRICS = {
    "path_nodes", "path_length", "min_clearance", "max_turn_deg", "max_curvature",
    "paper_kappa_max", "objective_j", "path_length_simplified", "length_ratio",
    "arrival_time", "arrival_ratio",
}
RATES = {
    "success_rate": lambda r: r["status"] == "solved",
    "valid_rate": lambda r: r["valid"] == "true",
    "invalid_rate": lambda r: r["status"] == "solved" and r["valid"] != "true",
}


def values(rows, metric):
    if metric in RATES:
        return [1.0 if RATES[metric](r) else 0.0 for r in rows]
    if metric in PATH_METRICS:
        rows = [r for r in rows if r["status"] == "solved" and r["valid"] == "true"]
    return [float(r[metric]) for r in rows if r[metric] != ""]


def over(metric):
    """summary.csv's `over` column for `metric`, from the same definition as values()."""
    if metric in RATES:
        return "all_trials_rate"
    return "valid_paths" if metric in PATH_METRICS else "all_trials"


def close(a, b):
    return math.isclose(a, b, rel_tol=1e-12, abs_tol=1e-12)


def check(directory):
    with open(f"{directory}/trials.csv", newline="") as f:
        trials = list(csv.DictReader(f))
    groups = {}
    for r in trials:
        groups.setdefault((r["scenario"], r["planner"]), []).append(r)
    checked, problems = 0, []
    with open(f"{directory}/summary.csv", newline="") as f:
        for row in csv.DictReader(f):
            v = np.array(values(groups[(row["scenario"], row["planner"])], row["metric"]))
            where = f"{directory}: {row['scenario']} {row['planner']} {row['metric']}"
            if row["over"] != over(row["metric"]):
                problems.append(f"{where}: over {row['over']!r} != {over(row['metric'])!r}")
                continue
            if int(row["n"]) != len(v):
                problems.append(f"{where}: n {row['n']} != {len(v)}")
                continue
            checked += 1
            if len(v) == 0:
                continue
            expected = {
                "mean": np.mean(v), "median": np.median(v),
                "q1": np.quantile(v, 0.25), "q3": np.quantile(v, 0.75),
                "min": np.min(v), "max": np.max(v),
            }
            for name, want in expected.items():
                if not close(float(row[name]), float(want)):
                    problems.append(f"{where}: {name} {row[name]} != numpy {want!r}")
    return checked, problems


def check_holm(directory):
    with open(f"{directory}/comparisons.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        return 0, []
    raw = np.array([float(r["p_value"]) for r in rows])
    raw = np.where(np.isnan(raw), 1.0, raw)
    want = multipletests(raw, method="holm")[1]
    problems = [
        f"{directory}: {r['scenario']} {r['metric']} {r['planner_a']} vs {r['planner_b']}: "
        f"p_holm {r['p_holm']} != statsmodels {w!r}"
        for r, w in zip(rows, want)
        if not close(float(r["p_holm"]), float(w))
    ]
    return len(rows), problems


def main():
    total, failed = 0, []
    for directory in sys.argv[1:]:
        checked, problems = check(directory)
        print(f"{directory}: {checked} summary rows agree with numpy {np.__version__}"
              if not problems else f"{directory}: {len(problems)} disagreements")
        tests, holm_problems = check_holm(directory)
        print(f"{directory}: {tests} Holm-adjusted p-values agree with statsmodels"
              if not holm_problems else f"{directory}: {len(holm_problems)} Holm disagreements")
        total += checked
        failed += problems + holm_problems
    for p in failed[:20]:
        print(p)
    if failed or total == 0:
        sys.exit(1)


if __name__ == "__main__":
    main()
