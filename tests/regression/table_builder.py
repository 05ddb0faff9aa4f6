#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""gp_sweep build on a fixture of real runs (tests/regression/sweep/builder.sweep: forty spheres
or globular grains, two St nodes, about a quarter of a second a run):

1. --plan runs nothing and names every node as short of the target;
2. a budget smaller than the first runs stops the build (exit 4) within one run of the budget;
3. two processes sharing the sweep bring every node to g_std / sqrt(n_runs) <= E with at least
   three runs, no job run twice (seeds 1..n at each node), and the table holds each node's mean,
   sd and count of its result files; its header names the target and the code versions;
4. a second build finds nothing to do and leaves the table as it is;
5. the node rules reach the jobs (gp_sweep case).

  table_builder.py GP_SWEEP SOURCE_DIR WORK_DIR"""
import csv
import io
import json
import math
import os
import re
import shutil
import subprocess
import sys

TARGET = 0.012


def build(gp_sweep, sweep, *args):
    return subprocess.run([gp_sweep, "build", sweep, "--target-se", str(TARGET), *args], stdout=subprocess.PIPE,
                          stderr=subprocess.STDOUT, text=True, env=dict(os.environ, OMP_NUM_THREADS="1"))


def results(out):
    """{node: {seed: (g, counts, core_s)}} from the result files."""
    nodes = {}
    for f in os.listdir(out):
        m = re.fullmatch(r"(\w+?_st\d+)_s(\d+)\.result\.json", f)
        if not m:
            continue
        r = json.load(open(os.path.join(out, f)))
        counts = r["status"] in ("equilibrium", "omega_equilibrium")
        nodes.setdefault(m.group(1), {})[int(m.group(2))] = (r["g_omega"], counts, r["run"]["wall_time_s"] * r["run"]["threads"])
    return nodes


def main():
    gp_sweep, src, work = sys.argv[1:4]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    for f in ("builder.sweep", "builder_base.case"):
        shutil.copy(os.path.join(src, "tests", "regression", "sweep", f), work)
    sweep = os.path.join(work, "builder.sweep")
    out = os.path.join(work, "out_builder")
    failures = []

    p = build(gp_sweep, sweep, "--plan")
    if p.returncode != 0 or "at 0 of 4 nodes" not in p.stdout or os.path.exists(out) and any(f.endswith(".result.json") for f in os.listdir(out)):
        failures.append(f"--plan: rc {p.returncode}, or it ran something:\n{p.stdout}")

    budget_h = 0.5 / 3600  # half a core-second: less than the first node's runs
    p = build(gp_sweep, sweep, "--budget-core-hours", str(budget_h))
    spent = sum(c for n in results(out).values() for _, _, c in n.values())
    largest = max((c for n in results(out).values() for _, _, c in n.values()), default=0)
    if p.returncode != 4 or "budget spent" not in p.stdout or spent > budget_h * 3600 + largest:
        failures.append(f"budget: rc {p.returncode} (want 4), spent {spent:.2f} core-s against {budget_h * 3600:.2f}:\n{p.stdout[-600:]}")

    env = dict(os.environ, OMP_NUM_THREADS="1")
    cmd = [gp_sweep, "build", sweep, "--target-se", str(TARGET)]
    two = [subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=env) for _ in range(2)]
    logs = [q.communicate()[0] for q in two]
    if any(q.returncode != 0 for q in two):
        failures.append(f"two processes: rc {[q.returncode for q in two]}:\n" + "\n".join(l[-800:] for l in logs))

    nodes = results(out)
    table_path = os.path.join(out, "t.v2.csv")
    text = open(table_path).read() if os.path.exists(table_path) else ""
    rows = list(csv.DictReader(io.StringIO("\n".join(l for l in text.splitlines() if not l.startswith("#")))))
    if len(rows) != 4 or len(nodes) != 4:
        failures.append(f"{len(rows)} table rows and {len(nodes)} nodes with results, want 4 and 4")
    by_stats = {}
    for name, runs in nodes.items():
        if sorted(runs) != list(range(1, len(runs) + 1)):
            failures.append(f"{name}: seeds {sorted(runs)}, not 1..n (a job run twice or skipped)")
        g = [x for x, counts, _ in runs.values() if counts]
        m = sum(g) / len(g)
        sd = math.sqrt(sum((x - m) ** 2 for x in g) / (len(g) - 1))
        by_stats[name] = (m, sd, len(g))
        if len(g) < 3 or sd / math.sqrt(len(g)) > TARGET:
            failures.append(f"{name}: {len(g)} runs, se {sd / math.sqrt(len(g)):.4f} (target {TARGET})")
    for r in rows:
        row = (float(r["g"]), float(r["g_std"]), int(r["n_runs"]))
        if not any(abs(row[0] - m) < 1e-12 and abs(row[1] - sd) < 1e-12 and row[2] == n for m, sd, n in by_stats.values()):
            failures.append(f"table row {row} is no node's mean, sd and count of its results {by_stats}")
    header = [l for l in text.splitlines() if l.startswith("#")]
    if not any(l.startswith("# target_se: g_std/sqrt(n_runs) <= 0.012 at 4 of 4 nodes") for l in header) or \
            not any(l.startswith("# code_versions: ") for l in header):
        failures.append("header lacks the target or the code versions:\n" + "\n".join(header))

    p = build(gp_sweep, sweep)
    n_before = sum(len(n) for n in nodes.values())
    if p.returncode != 0 or sum(len(n) for n in results(out).values()) != n_before or "left as it is" not in p.stdout:
        failures.append(f"second build: rc {p.returncode}, or it ran more, or rewrote the table:\n{p.stdout[-600:]}")

    case = subprocess.run([gp_sweep, "case", sweep, "ball_st30_s1"], stdout=subprocess.PIPE, text=True, check=True).stdout
    for line in ("implicit_dashpot = true", "dt_fraction = 0.14", "free_flight_steps = 32"):
        if line not in case:
            failures.append(f"node rules: '{line}' not in the job's case")

    for f in failures:
        print("FAIL:", f)
    print(f"{sum(len(n) for n in nodes.values())} runs, nodes {by_stats}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
