#!/usr/bin/env python3
"""bench/lamp_difference_by_cloth.py and bench/achromatic_tint.py on hand-made inputs.

    bench_tools_test.py SOURCE_DIR      (ctest bench_tools_test)
"""
import csv
import json
import os
import subprocess
import sys
import tempfile

source = sys.argv[1]
failures = []


def check(condition, what):
    if not condition:
        failures.append(what)
        print("FAIL:", what)


def run(script, *args):
    return subprocess.run([sys.executable, os.path.join(source, "bench", script), *args],
                          capture_output=True, text=True)


def table_rows(stdout):
    return [[cell.strip() for cell in line.strip("|").split("|")] for line in stdout.splitlines()
            if line.startswith("|") and not line.startswith("|---")]


paper = json.load(open(os.path.join(source, "reports", "data", "paper_tables.json")))
lux, cloths = paper["lux"], paper["cloths"]

with tempfile.TemporaryDirectory() as tmp:
    # A run whose fluorescent cells are the paper's plus 0.3 and whose LED cells are the paper's
    # LED cells plus 0.1: each cloth's difference is the paper's + 0.2, so r = +1.
    tables = os.path.join(tmp, "run", "report", "tables")
    os.makedirs(tables)
    with open(os.path.join(tables, "fitness.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["setting", "light_source", "cloth", "lux", "mean_fitness"])
        for light, shift in (("fluorescent", 0.3), ("led", 0.1)):
            for x in lux:
                for i, cloth in enumerate(cloths):
                    w.writerow(["default", light, cloth, x, paper["fitness"][light][str(x)][i] + shift])
    out = run("lamp_difference_by_cloth.py", "shifted=" + os.path.join(tmp, "run"))
    check(out.returncode == 0, f"lamp_difference_by_cloth.py exits 0 ({out.returncode}: {out.stderr})")
    rows = table_rows(out.stdout)
    check(len(rows) == 3 and rows[1][0] == "the paper (Tables 1-2)" and rows[2][0] == "shifted",
          "a header, the paper's row and the run's row")
    if len(rows) == 3:
        for i in range(len(cloths)):
            check(abs(float(rows[2][1 + i]) - float(rows[1][1 + i]) - 0.2) < 0.0101,
                  f"{cloths[i]}: the run's difference is the paper's + 0.2")
        check(rows[2][-1] == "+1.00", f"r with the paper is +1.00 (got {rows[2][-1]})")
    # Two runs: a mean and a standard deviation over them per cloth (the same run twice: sd 0).
    out = run("lamp_difference_by_cloth.py", "a=" + os.path.join(tmp, "run"), "b=" + os.path.join(tmp, "run"))
    rows = table_rows(out.stdout)
    check(len(rows) == 6 and rows[4][0] == "mean over the runs" and rows[4][1:13] == rows[2][1:13]
          and rows[5][1:13] == ["0.00"] * 12, f"mean and sd rows over two runs ({rows[4:]})")
    # A run without the LED cells is refused before anything is printed.
    os.makedirs(os.path.join(tmp, "half", "report", "tables"))
    with open(os.path.join(tmp, "half", "report", "tables", "fitness.csv"), "w") as f:
        f.write("setting,light_source,cloth,lux,mean_fitness\ndefault,fluorescent,No.1,100,1.0\n")
    out = run("lamp_difference_by_cloth.py", "half=" + os.path.join(tmp, "half"))
    check(out.returncode != 0 and "no cell" in out.stderr and out.stdout == "",
          f"a run without every cell is refused, nothing printed ({out.returncode}: {out.stderr!r})")
    out = run("lamp_difference_by_cloth.py", "missing=" + os.path.join(tmp, "nothing"))
    check(out.returncode != 0 and "fitness.csv: not found" in out.stderr, "a missing report is named")

    # achromatic_tint.py: one cell whose pixels keep their model colour, one whose pixels are cast.
    points = os.path.join(tmp, "points.csv")
    with open(points, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["cloth", "light", "lux", "repeat", "inner", "model_r", "model_g", "model_b",
                    "pixel_r", "pixel_g", "pixel_b", "model_sheet_v", "frame_sheet_v", "background_sheet_v"])
        for _ in range(2):
            w.writerow(["No.6", "fluorescent", 400, 0, 1, 100, 100, 110, 100, 100, 110, 0, 0, 0])
            w.writerow(["No.6", "led", 400, 0, 1, 100, 100, 110, 110, 110, 100, 0, 0, 0])
            w.writerow(["No.6", "led", 400, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0])  # S_out: left out
    out = run("achromatic_tint.py", points)
    check(out.returncode == 0, f"achromatic_tint.py exits 0 ({out.stderr})")
    rows = {(r[1], r[2]): r for r in table_rows(out.stdout)[1:]}
    fl, led = rows.get(("fluorescent", "400")), rows.get(("led", "400"))
    check(fl is not None and fl[3:7] == ["2", "100/100/110", "240", "10.0"] and fl[-1] == "1.00",
          f"the uncast cell: 2 points, hue 240, chroma 10, all within 30 deg ({fl})")
    check(led is not None and led[8] == "60" and led[-1] == "0.00",
          f"the cast cell: frame hue 60 (yellow), none within 30 deg ({led})")
    out = run("achromatic_tint.py", os.path.join(tmp, "nothing.csv"))
    check(out.returncode != 0 and "cannot read" in out.stderr, f"a missing points file is named ({out.stderr!r})")

print("bench_tools_test:", "FAILED" if failures else "passed", f"({len(failures)} failures)")
sys.exit(1 if failures else 0)
