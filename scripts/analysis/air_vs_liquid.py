#!/usr/bin/python3
"""The gas at St = 1e4 beside the table's liquid at St = 1e4 and gas at St = 1e5 (markdown).

usage: scripts/analysis/air_vs_liquid.py [AIR_DIR [TABLE_DIR]]   (defaults runs/air_vs_liquid, runs/tables_bulk)

Per shape: each seed's g in Omega and the mean (sd) of the three runs, and the gas-minus-liquid
and gas-minus-gas differences with the standard error of a difference of two means.
"""
import glob
import json
import math
import os
import sys

air = sys.argv[1] if len(sys.argv) > 1 else "runs/air_vs_liquid"
table = sys.argv[2] if len(sys.argv) > 2 else "runs/tables_bulk"


def seeds(folder, shape, node):
    return [json.load(open(p))["g_omega"] for p in sorted(glob.glob(os.path.join(folder, f"{shape}_{node}_s*.result.json")))]


def stat(g):
    m = sum(g) / len(g)
    sd = math.sqrt(sum((x - m) ** 2 for x in g) / (len(g) - 1)) if len(g) > 1 else float("nan")
    return m, sd


def diff(a, b):
    (ma, sa), (mb, sb) = stat(a), stat(b)
    return f"{ma - mb:+.3f} ± {math.sqrt(sa ** 2 / len(a) + sb ** 2 / len(b)):.3f}"


print("| shape | liquid, St = 1e4 (table) | gas, St = 1e4 | gas, St = 1e5 (table) | gas 1e4 − liquid 1e4 | gas 1e4 − gas 1e5 |")
print("|---|---|---|---|---|---|")
for shape in ("sphere", "globular06", "dendrite90", "dendrite45"):
    liq, gas, gas5 = seeds(table, shape, "st1e4"), seeds(air, shape, "st1e4air"), seeds(table, shape, "st1e5")
    if not (liq and gas and gas5):
        continue
    cell = lambda g: ", ".join(f"{x:.4f}" for x in g) + " (mean {:.3f}, sd {:.3f})".format(*stat(g))
    print(f"| {shape} | {cell(liq)} | {cell(gas)} | {cell(gas5)} | {diff(gas, liq)} | {diff(gas, gas5)} |")
