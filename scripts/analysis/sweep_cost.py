#!/usr/bin/python3
"""Wall time of the table sweep's finished runs, by shape and St node.

usage: scripts/analysis/sweep_cost.py [RUNS_DIR]   (default runs/tables_bulk; markdown)

Per (shape, node): the mean wall time of its finished runs (one thread each; the VM's other core
busy, so upper bounds), and the total so far.
"""
import collections
import glob
import json
import os
import re
import sys

runs = sys.argv[1] if len(sys.argv) > 1 else "runs/tables_bulk"
wall = collections.defaultdict(list)
for p in glob.glob(os.path.join(runs, "*.result.json")):
    m = re.match(r"(.+)_(st[^_]+)_s(\d+)\.result\.json$", os.path.basename(p))
    if m:
        wall[(m.group(1), m.group(2))].append(json.load(open(p))["run"]["wall_time_s"])
shapes = sorted({s for s, _ in wall})
nodes = sorted({n for _, n in wall}, key=lambda n: float(n[2:]))
print("| shape | " + " | ".join(nodes) + " |")
print("|---|" + "---|" * len(nodes))
for s in shapes:
    cells = [f"{sum(wall[(s, n)]) / len(wall[(s, n)]):.0f} ({len(wall[(s, n)])})" if (s, n) in wall else "–" for n in nodes]
    print(f"| {s} | " + " | ".join(cells) + " |")
done = sum(sum(v) for v in wall.values())
n_done = sum(len(v) for v in wall.values())
print(f"\n{n_done} runs finished, {done / 3600:.2f} core-hours (mean wall time in s, runs in brackets)")
