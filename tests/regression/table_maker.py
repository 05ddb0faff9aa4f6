#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""The table maker (gp_sweep table, as scripts/finish_tables.sh calls it) on a fixture: two
shapes listed out of chi order, three St nodes listed out of St order, three replicas a node,
fake results with chosen g. The table must hold, per node, the mean, the sample sd and the count
of the runs that count; a run stopped at its time limit with half its grains awake and no trace
does not count; shapes come out by chi and nodes by St; the header names the family and the
command; grainpack table validate accepts it.

  table_maker.py GP_SWEEP GRAINPACK SOURCE_DIR WORK_DIR"""
import csv
import io
import json
import math
import os
import shutil
import subprocess
import sys

SHAPES = [("glob", "shape=globular xi=0.6 n_grains=20", 0.867), ("ball", "shape=sphere n_grains=20", 1.0)]
NODES = [("fast", 100.0), ("slow", 0.01), ("mid", 1.0)]  # listed out of St order on purpose


def g_of(shape, node, seed):
    """A distinct g for every run, so that a wrong pairing of runs and nodes shows."""
    base = {"glob": 0.40, "ball": 0.55}[shape] + {"slow": 0.0, "mid": 0.01, "fast": 0.02}[node]
    return base + 0.003 * seed * seed


def main():
    gp_sweep, grainpack, src, work = sys.argv[1:5]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(os.path.join(work, "out"))
    shutil.copy(os.path.join(src, "tests", "regression", "sweep", "base.case"), work)
    with open(os.path.join(work, "t.sweep"), "w") as f:
        f.write("base = base.case\nout_dir = out\ntable = t.v2.csv\nfamily = globular\nreplicas = 3\n")
        for name, keys, _ in SHAPES:
            f.write(f"vary = name={name} {keys}\n")
        for name, st in NODES:
            f.write(f"st_node = name={name} fluid=groups stokes_number={st:g} density_ratio=0.85 drag_time_s=0\n")
    expect = {}
    for shape, _, chi in SHAPES:
        for node, st in NODES:
            counted = []
            for seed in (1, 2, 3):
                g = g_of(shape, node, seed)
                r = {"status": "equilibrium", "g_omega": g, "g_omega_bootstrap_se": 0.004, "chi": chi, "n_cells_omega": 10,
                     "run": {"awake_at_stop": 0}, "resolved_inputs": {"n_grains": "20"}}
                # One run that does not count: at its time limit, half its grains awake, no trace.
                if (shape, node, seed) == ("ball", "mid", 3):
                    r["status"] = "time_limit"
                    r["run"]["awake_at_stop"] = 10
                else:
                    counted.append(g)
                with open(os.path.join(work, "out", f"{shape}_{node}_s{seed}.result.json"), "w") as f:
                    json.dump(r, f)
            m = sum(counted) / len(counted)
            sd = math.sqrt(sum((x - m) ** 2 for x in counted) / (len(counted) - 1))
            expect[(chi, round(math.log10(st), 6))] = (m, sd, len(counted))
    failures = []
    listing = subprocess.run([gp_sweep, "list", "--json", os.path.join(work, "t.sweep")], stdout=subprocess.PIPE, text=True, check=True)
    jobs = [json.loads(l) for l in listing.stdout.splitlines()]
    not_counted = [j["name"] for j in jobs if not j["counts"]]
    if len(jobs) != 18 or not_counted != ["ball_mid_s3"]:
        failures.append(f"gp_sweep list --json: {len(jobs)} jobs, not counted {not_counted} (want 18, ['ball_mid_s3'])")
    subprocess.run([gp_sweep, "table", os.path.join(work, "t.sweep")], stdout=subprocess.PIPE, stderr=subprocess.PIPE, check=True)
    text = open(os.path.join(work, "t.v2.csv")).read()
    header = [l for l in text.splitlines() if l.startswith("#")]
    if "# family: globular" not in header or not any(l.startswith("# command: gp_sweep table") for l in header):
        failures.append("header lacks the family or the command")
    rows = list(csv.DictReader(io.StringIO("\n".join(l for l in text.splitlines() if not l.startswith("#")))))
    order = [(float(r["chi"]), float(r["log10_st"])) for r in rows]
    if order != sorted(order):
        failures.append(f"nodes not ordered by chi, then St: {order}")
    if len(rows) != len(expect):
        failures.append(f"{len(rows)} rows, want {len(expect)}")
    for r in rows:
        key = (float(r["chi"]), round(float(r["log10_st"]), 6))
        if key not in expect:
            failures.append(f"unexpected node {key}")
            continue
        m, sd, n = expect[key]
        if abs(float(r["g"]) - m) > 1e-12 or abs(float(r["g_std"]) - sd) > 1e-12 or int(r["n_runs"]) != n:
            failures.append(f"node {key}: g {r['g']}, g_std {r['g_std']}, n_runs {r['n_runs']}; want {m}, {sd}, {n}")
    v = subprocess.run([grainpack, "table", "validate", os.path.join(work, "t.v2.csv")], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if v.returncode != 0:
        failures.append("grainpack table validate: " + v.stderr.strip())
    if failures:
        print("\n".join(failures), file=sys.stderr)
        return 1
    print(f"table maker: {len(rows)} nodes, means, sds and counts as the fixture's runs give them")
    return 0


if __name__ == "__main__":
    sys.exit(main())
