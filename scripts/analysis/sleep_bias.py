#!/usr/bin/python3
"""The table's low-St nodes with sleeping (runs/tables_bulk_sleeping) against without (runs/tables_bulk).

usage: scripts/analysis/sleep_bias.py [SLEEPING_DIR [NO_SLEEP_DIR]]   (markdown; nodes St = 0.01, 0.1, 1)
"""
import glob
import json
import math
import os
import sys

slept = sys.argv[1] if len(sys.argv) > 1 else "runs/tables_bulk_sleeping"
awake = sys.argv[2] if len(sys.argv) > 2 else "runs/tables_bulk"


def seeds(folder, shape, node):
    return [json.load(open(p))["g_omega"] for p in sorted(glob.glob(os.path.join(folder, f"{shape}_{node}_s*.result.json")))]


print("| shape | St | sleeping: mean (runs) | no sleeping: mean (sd, runs) | no − yes |")
print("|---|---|---|---|---|")
shapes = ["sphere"] + [f"globular{x}" for x in ("02", "04", "06", "08", "10")] + [f"dendrite{t}" for t in (40, 45, 50, 60, 75, 90)]
for node, st in (("st1e-2", "0.01"), ("st1e-1", "0.1"), ("st1e0", "1")):
    for shape in shapes:
        a, b = seeds(slept, shape, node), seeds(awake, shape, node)
        if not a or not b:
            continue
        ma, mb = sum(a) / len(a), sum(b) / len(b)
        sb = math.sqrt(sum((x - mb) ** 2 for x in b) / (len(b) - 1)) if len(b) > 1 else float("nan")
        print(f"| {shape} | {st} | {ma:.4f} ({len(a)}) | {mb:.4f} ({sb:.4f}, {len(b)}) | {mb - ma:+.3f} |")
