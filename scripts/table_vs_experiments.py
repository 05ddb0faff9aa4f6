#!/usr/bin/env python3
"""Compares a family table with the DEM rows of docs/validation/experiments.csv at the experiments'
own Stokes numbers (issue 11's bar: within the replica scatter).

    /usr/bin/python3 scripts/table_vs_experiments.py TABLE [EXPERIMENTS_CSV] [GRAINPACK]

For each row whose shape the table holds (spheres at chi = 1 in either family, the theta = 45 deg
dendrites in the dendritic one), it looks the table up with `grainpack lookup` at the row's chi and
St and prints a Markdown table: the table's g and replica sd, the experiment case's g and sd, and
the difference against their combined scatter sqrt(sd_table^2 + sd_case^2).
"""
import csv
import glob
import json
import math
import os
import subprocess
import sys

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
print("| shape | fluid | St | table g | table sd (n) | case g | case sd (n) | table − case | combined sd | within |")
print("|---|---|---|---|---|---|---|---|---|---|")
misses = 0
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
                  f"({r['n_runs']}) | – | – | {why} |")
            continue
        v = dict(kv.split("=") for kv in out.stdout.split())
        g, sd, n = float(v["g"]), float(v["g_std"]), int(v["min_runs"])
        gc, sdc = float(r["g_dem"]), float(r["g_dem_sd"])
        comb = math.hypot(sd, sdc)
        within = abs(g - gc) <= comb if n > 1 else None
        misses += within is False
        mark = "n/a (one run)" if within is None else ("yes" if within else "**no**")
        print(f"| {r['shape']} | {r['fluid']} | {st:.4g} | {g:.4f} | {sd:.4f} ({n}) | {gc:.4f} | {sdc:.4f} ({r['n_runs']}) | "
              f"{g - gc:+.4f} | {comb:.4f} | {mark} |")
sys.exit(1 if misses else 0)
