#!/usr/bin/env python3
"""Compares a family table with the DEM rows of docs/validation/experiments.csv at the experiments'
own Stokes numbers.

    /usr/bin/python3 scripts/table_vs_experiments.py TABLE [EXPERIMENTS_CSV] [GRAINPACK]

For each row whose shape the table holds (spheres at chi = 1 in either family, the theta = 45 deg
dendrites in the dendritic one), it looks the table up with `grainpack lookup` at the row's chi and
St and prints a Markdown table: the table's g and replica sd, the experiment case's g and sd, and
the difference against their combined scatter sqrt(sd_table^2 + sd_case^2). A row passes within 2
combined sd. Over the rows, chi^2 = sum of z^2 with z the difference over its standard error,
sqrt(sd_table^2/n_table + sd_case^2/n_case) (each side a mean of its runs), against the chi^2
distribution with one degree of freedom a row: the set passes at p >= 0.05. Exit 1 if a row or
the set fails.
"""
import csv
import glob
import json
import math
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from table_stats import chi2_survival  # noqa: E402

table = sys.argv[1]
rows_csv = sys.argv[2] if len(sys.argv) > 2 else "docs/validation/experiments.csv"
tool = sys.argv[3] if len(sys.argv) > 3 else "build/tools/grainpack"


def family(path):
    with open(path) as f:
        for line in f:
            if line.startswith("#") and "family:" in line:
                return line.split("family:", 1)[1].strip()
    return "any"


def chi_of(shape):
    """chi from the experiment cases' own results (the runs experiments_csv.py reads)."""
    if shape == "sphere":
        return 1.0
    for path in sorted(glob.glob(f"runs/experiments_periodic_1002/{shape}_*.result.json")):
        with open(path) as f:
            return json.load(f)["chi"]
    sys.exit(f"no result of {shape} in runs/experiments_periodic_1002/ to take chi from")


fam = family(table)
print(f"table `{table}` (family {fam}) against `{rows_csv}`\n")
print("| shape | fluid | St | table g | table sd (n) | case g | case sd (n) | table − case | combined sd | / combined sd | se of the difference | z | within 2 combined sd |")
print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
misses = 0
chi2, rows = 0.0, 0
with open(rows_csv) as f:
    for r in csv.DictReader(f):
        if not r["g_dem"] or (r["shape"] != "sphere" and fam == "globular"):
            continue
        chi, st = chi_of(r["shape"]), float(r["st"])
        out = subprocess.run([tool, "lookup", "--chi", f"{chi:.10g}", "--st", f"{st:.10g}", "--table", table],
                             capture_output=True, text=True)
        if out.returncode != 0:
            why = "outside the table" if "outside its valid domain" in out.stderr else out.stderr.strip()
            print(f"| {r['shape']} | {r['fluid']} | {st:.4g} | – | – | {float(r['g_dem']):.4f} | {float(r['g_dem_sd']):.4f} "
                  f"({r['n_runs']}) | – | – | – | – | – | {why} |")
            continue
        v = dict(kv.split("=") for kv in out.stdout.split())
        g, sd, n = float(v["g"]), float(v["g_std"]), int(v["min_runs"])
        gc, sdc = float(r["g_dem"]), float(r["g_dem_sd"])
        nc = int(r["n_runs"])
        comb = math.hypot(sd, sdc)
        se = math.sqrt(sd * sd / n + sdc * sdc / nc) if n > 1 else float("nan")
        within = abs(g - gc) <= 2 * comb if n > 1 else None
        misses += within is False
        if n > 1:
            chi2 += ((g - gc) / se) ** 2
            rows += 1
        mark = "n/a (one run)" if within is None else ("yes" if within else "**no**")
        print(f"| {r['shape']} | {r['fluid']} | {st:.4g} | {g:.4f} | {sd:.4f} ({n}) | {gc:.4f} | {sdc:.4f} ({r['n_runs']}) | "
              f"{g - gc:+.4f} | {comb:.4f} | {(g - gc) / comb:+.2f} | {se:.4f} | {(g - gc) / se:+.2f} | {mark} |")
p = chi2_survival(chi2, rows) if rows else float("nan")
print(f"\nchi^2 = {chi2:.2f} over {rows} rows (z from the standard error of each difference), p = {p:.3f}: "
      f"{'the set passes' if rows and p >= 0.05 else '**the set fails**'} (p >= 0.05); {misses} row(s) beyond 2 combined sd.")
sys.exit(1 if misses or not rows or p < 0.05 else 0)
