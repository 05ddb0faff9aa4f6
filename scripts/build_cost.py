#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""What a table build cost, by St column, and what another target would cost.

usage: scripts/build_cost.py RUNS_DIR SHAPES   (SHAPES: comma-separated name prefixes, e.g.
       sphere,globular; markdown on stdout)

Per St column: the nodes, the runs (those that count and those that do not), their mean cost
(wall time x threads), the runs per node (mean, largest), the core-hours. Then the cost the same
nodes would need at other targets E: each node max(3, ceil(sd^2 / E^2)) runs of its own mean cost,
sd its replica sd (a projection from the measured sds and costs, not a run)."""
import collections
import glob
import json
import math
import os
import re
import sys

runs_dir, prefixes = sys.argv[1], sys.argv[2].split(",")
nodes = collections.defaultdict(lambda: {"g": [], "cost": [], "not_counted": 0})
for p in glob.glob(os.path.join(runs_dir, "*.result.json")):
    m = re.match(r"(.+)_(st[^_]+)_s(\d+)\.result\.json$", os.path.basename(p))
    if not m or not any(m.group(1).startswith(x) for x in prefixes):
        continue
    r = json.load(open(p))
    n = nodes[(m.group(1), m.group(2))]
    n["cost"].append(r["run"]["wall_time_s"] * r["run"].get("threads", 1))
    if r["status"] in ("equilibrium", "omega_equilibrium") or r["status"] == "time_limit":
        n["g"].append(r["g_omega"])  # (time-limited runs judged by gp_dem judge; here all kept for the cost)
    else:
        n["not_counted"] += 1


def st_value(name):
    return float(name[2:].replace("e", "e"))


columns = sorted({st for _, st in nodes}, key=st_value)
print("| St node | nodes | runs | mean core-s a run | runs a node (mean, largest) | core-h |")
print("|---|---|---|---|---|---|")
total = 0.0
for st in columns:
    ns = [v for (s, c), v in nodes.items() if c == st]
    runs = sum(len(v["cost"]) for v in ns)
    cost = sum(sum(v["cost"]) for v in ns)
    total += cost
    per = [len(v["cost"]) for v in ns]
    print(f"| {st} | {len(ns)} | {runs} | {cost / runs:.1f} | {sum(per) / len(per):.1f}, {max(per)} | {cost / 3600:.3f} |")
print(f"| all | {len(nodes)} | {sum(len(v['cost']) for v in nodes.values())} | – | – | **{total / 3600:.2f}** |")
print("\nProjected cost of the same nodes at other targets (their measured sds and costs):\n")
print("| target se | runs | core-h |")
print("|---|---|---|")
for e in (0.008, 0.006, 0.005, 0.004, 0.003, 0.002):
    runs = cost = 0
    for v in nodes.values():
        g = v["g"]
        if len(g) < 2:
            continue
        m = sum(g) / len(g)
        sd = math.sqrt(sum((x - m) ** 2 for x in g) / (len(g) - 1))
        n = max(3, math.ceil(sd * sd / (e * e)))
        runs += n
        cost += n * sum(v["cost"]) / len(v["cost"])
    print(f"| {e} | {runs} | {cost / 3600:.2f} |")
