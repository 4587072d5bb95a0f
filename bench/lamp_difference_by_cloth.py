#!/usr/bin/env python3
"""Which cloths carry the lamp difference: fluorescent - LED by cloth, runs against the paper.

    bench/lamp_difference_by_cloth.py NAME=RUN_DIR [NAME=RUN_DIR ...]

For each run directory (already reported: `photomodel report RUN_DIR`, which writes
report/tables/fitness.csv), each cloth's mean over the paper's five lux levels of (mean F under
fluorescent - mean F under LED), the cell means over trials as the lab twin's targets use them
(docs/lab_fit.md, "The targets"); the paper's row from reports/data/paper_tables.json; and the
Pearson r between each run's twelve values and the paper's; with two or more runs (say the seed
pairs of bench/lab_twin_seeds.sh), each cloth's mean and standard deviation over them. A Markdown
table on stdout.
Standard library only.
"""
import csv
import json
import os
import statistics
import sys

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")


def paper_differences():
    tables = json.load(open(os.path.join(ROOT, "reports", "data", "paper_tables.json")))
    fl, led = tables["fitness"]["fluorescent"], tables["fitness"]["led"]
    return tables["lux"], tables["cloths"], {
        cloth: statistics.mean(fl[str(lux)][i] - led[str(lux)][i] for lux in tables["lux"])
        for i, cloth in enumerate(tables["cloths"])}


def run_differences(run_dir, lux_levels, cloths):
    path = os.path.join(run_dir, "report", "tables", "fitness.csv")
    if not os.path.isfile(path):
        sys.exit(f"{path}: not found (run `photomodel report {run_dir}` first)")
    means = {}
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            if row.get("setting", "default") == "default":
                means[(row["light_source"].lower(), row["cloth"], int(float(row["lux"])))] = float(row["mean_fitness"])
    out = {}
    for cloth in cloths:
        try:
            out[cloth] = statistics.mean(means[("fluorescent", cloth, lux)] - means[("led", cloth, lux)]
                                         for lux in lux_levels)
        except KeyError as e:
            sys.exit(f"{path}: no cell {e.args[0]} (the run must hold the paper's 12 cloths x 2 lights x 5 lux)")
    return out


def pearson(a, b):
    ma, mb = statistics.mean(a), statistics.mean(b)
    sab = sum((x - ma) * (y - mb) for x, y in zip(a, b))
    saa = sum((x - ma) ** 2 for x in a)
    sbb = sum((y - mb) ** 2 for y in b)
    return sab / (saa * sbb) ** 0.5 if saa > 0 and sbb > 0 else float("nan")


def main():
    runs = [arg.split("=", 1) for arg in sys.argv[1:]]
    if not runs or any(len(r) != 2 or not r[0] for r in runs):
        sys.exit("usage: lamp_difference_by_cloth.py NAME=RUN_DIR [NAME=RUN_DIR ...]")
    lux_levels, cloths, paper = paper_differences()
    diffs = [(name, run_differences(run_dir, lux_levels, cloths)) for name, run_dir in runs]
    print("| fluorescent - LED | " + " | ".join(cloths) + " | r with the paper |")
    print("|---" * (len(cloths) + 2) + "|")
    print("| the paper (Tables 1-2) | " + " | ".join(f"{paper[c]:+.2f}" for c in cloths) + " | |")
    for name, diff in diffs:
        r = pearson([paper[c] for c in cloths], [diff[c] for c in cloths])
        print(f"| {name} | " + " | ".join(f"{diff[c]:+.2f}" for c in cloths) + f" | {r:+.2f} |")
    if len(diffs) > 1:
        per_cloth = {c: [diff[c] for _, diff in diffs] for c in cloths}
        print("| mean over the runs | " + " | ".join(f"{statistics.mean(per_cloth[c]):+.2f}" for c in cloths) + " | |")
        print("| sd over the runs | " + " | ".join(f"{statistics.stdev(per_cloth[c]):.2f}" for c in cloths) + " | |")


if __name__ == "__main__":
    main()
