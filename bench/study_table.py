#!/usr/bin/env python3
"""Prints a sweep's summary.csv as the Markdown table docs/RESULTS.md shows: one row per
parameter point, one column per study metric, "mean ± std" over the seeds, then the mean CPU
time and peak memory of the finished runs (results.csv's cost columns, when it has them).

Usage: bench/study_table.py DIR [--digits 4]   (DIR: the --out of `slamsim sweep`)
"""
import csv
import json
import sys


def main():
    args = sys.argv[1:]
    digits = 4
    if "--digits" in args:
        i = args.index("--digits")
        digits = int(args[i + 1])
        del args[i:i + 2]
    if len(args) != 1:
        sys.exit(__doc__)
    folder = args[0]
    plan = json.load(open(f"{folder}/sweep.json"))
    keys = [p["key"] for p in plan["parameters"]]
    rows = list(csv.DictReader(open(f"{folder}/summary.csv")))
    metrics = [m for m in plan["metrics"] if any(r["metric"] == m for r in rows)]
    cells = {}
    for r in rows:
        text = "" if r["mean"] == "" else f"{float(r['mean']):.{digits}g}"
        if r["std"] != "":
            text += f" ± {float(r['std']):.{digits}g}"
        cells[(int(r["point"]), r["metric"])] = text
    costs = {}
    cost_names = ["cpu_time_s", "peak_rss_mb"]
    runs = list(csv.DictReader(open(f"{folder}/results.csv")))
    if runs and all(c in runs[0] for c in cost_names):
        for c in cost_names:
            for point in range(len(plan["points"])):
                vals = [float(r[c]) for r in runs
                        if int(r["point"]) == point and r["status"] == "finished" and r[c] != ""]
                costs[(point, c)] = f"{sum(vals) / len(vals):.{digits}g}" if vals else ""
    else:
        cost_names = []
    print("| " + " | ".join(keys + metrics + cost_names) + " |")
    print("|" + "---|" * (len(keys) + len(metrics) + len(cost_names)))
    for point, values in enumerate(plan["points"]):
        row = values + [cells.get((point, m), "") for m in metrics]
        row += [costs.get((point, c), "") for c in cost_names]
        print("| " + " | ".join(row) + " |")


if __name__ == "__main__":
    main()
