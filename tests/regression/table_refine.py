#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""gp_sweep build --refine end to end, on real runs (tests/regression/sweep/refine.sweep: globular
xi = 0.2, 0.6, 1.0 of the builder's forty-grain fixture, two St nodes):

1. without --refine the build adds no node;
2. with --refine 1, once every node meets the target, the shape node that misses the straight
   line between its neighbours (xi = 0.6 here, by far) gets a shape line halfway between it and a
   neighbour in xi, appended to OUT_DIR/build_nodes.sweep; the report names the node and its chi^2;
3. the added node is built to the target like the others (every job done, seeds 1..n) and the
   table holds four chi rows; a second --refine 1 build adds at most one node more.

  table_refine.py GP_SWEEP SOURCE_DIR WORK_DIR"""
import os
import re
import shutil
import subprocess
import sys

from table_builder import build  # the same fixture runs, at its target se


def added_lines(out):
    path = os.path.join(out, "build_nodes.sweep")
    return [l for l in open(path).read().splitlines() if l.strip() and not l.startswith("#")] if os.path.exists(path) else []


def table_chis(out):
    path = os.path.join(out, "t.v2.csv")
    if not os.path.exists(path):
        return set()
    rows = [l for l in open(path).read().splitlines() if l and not l.startswith("#")][1:]
    return {l.split(",")[0] for l in rows}


def main():
    gp_sweep, src, work = sys.argv[1:4]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    for f in ("refine.sweep", "builder_base.case"):
        shutil.copy(os.path.join(src, "tests", "regression", "sweep", f), work)
    sweep = os.path.join(work, "refine.sweep")
    out = os.path.join(work, "out_refine")
    failures = []

    p = build(gp_sweep, sweep)
    if p.returncode != 0 or added_lines(out) or len(table_chis(out)) != 3:
        failures.append(f"without --refine: rc {p.returncode}, added {added_lines(out)}, {len(table_chis(out))} chi rows (want 3)")

    p = build(gp_sweep, sweep, "--refine", "1")
    lines = added_lines(out)
    miss = re.search(r"shape node (\d+) misses the line between its neighbours \(chi\^2 ([0-9.]+) over 2 rows", p.stdout)
    if p.returncode != 0 or len(lines) != 1 or not miss:
        failures.append(f"--refine 1: rc {p.returncode}, added {lines} (want one line), report:\n{p.stdout[-1500:]}")
    elif not re.fullmatch(r"vary = name=glob0\.[48] kn_impact_n_m=1e5 shape=globular xi=0\.[48]", lines[0]):
        failures.append(f"--refine 1 added '{lines[0]}', not a shape halfway between xi = 0.6 and a neighbour (0.4 or 0.8)")
    listing = subprocess.run([gp_sweep, "list", sweep], stdout=subprocess.PIPE, text=True).stdout
    done = re.search(r"(\d+) of (\d+) jobs done", listing)
    if not done or done.group(1) != done.group(2):
        failures.append(f"after --refine 1 not every job is done: {done.group(0) if done else listing[-300:]}")
    if lines:
        name = re.search(r"name=(\S+)", lines[0]).group(1)
        seeds = {}
        for f in os.listdir(out):
            m = re.fullmatch(re.escape(name) + r"_(st\d+)_s(\d+)\.result\.json", f)
            if m:
                seeds.setdefault(m.group(1), []).append(int(m.group(2)))
        if sorted(seeds) != ["st30", "st300"] or any(sorted(s) != list(range(1, len(s) + 1)) or len(s) < 3 for s in seeds.values()):
            failures.append(f"the added node's runs: {seeds} (want seeds 1..n, n >= 3, at both St nodes)")
    if len(table_chis(out)) != 4:
        failures.append(f"the table after --refine 1 has {len(table_chis(out))} chi rows, want 4")

    p = build(gp_sweep, sweep, "--refine", "1")
    if p.returncode != 0 or len(added_lines(out)) > 2:
        failures.append(f"second --refine 1: rc {p.returncode}, {len(added_lines(out))} added lines (want at most 2)")

    for f in failures:
        print("FAIL:", f)
    print(f"added: {added_lines(out)}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
