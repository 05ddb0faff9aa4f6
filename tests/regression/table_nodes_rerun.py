#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""The shipped tables' runs are reproducible by the code that ships: one node job of each regime
(viscous, no sleeping; inertial with sleeping; air after a free fall), its case printed by
gp_sweep case from the table's sweep and run by gp_dem on one thread, must give the committed
result bit for bit: the same status, steps, simulated time, g in Omega and hash of every grain's
final state.

  table_nodes_rerun.py GP_SWEEP GP_DEM SOURCE_DIR WORK_DIR"""
import json
import os
import shutil
import subprocess
import sys

# (sweep, job): the cheapest committed job of each regime.
JOBS = [
    ("precompute/sweeps/tables_globular.v3.sweep", "globular02_st3e0_s1"),  # St = 3.16: viscous, no sleeping
    ("precompute/sweeps/tables_globular.v3.sweep", "sphere_st1e2_s1"),      # St = 100: inertial, sleeping
    ("precompute/sweeps/tables_globular.v3.sweep", "globular02_st3e5_s1"),  # St = 3.16e5: air, free fall
]
FIELDS = ("status", "g_omega")
RUN_FIELDS = ("steps", "sim_time_s", "final_state_hash")


def main():
    gp_sweep, gp_dem, src, work = sys.argv[1:5]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    failures = []
    for sweep, job in JOBS:
        committed_path = os.path.join(src, "runs", "tables_v3", job + ".result.json")
        committed = json.load(open(committed_path))
        case = subprocess.run([gp_sweep, "case", os.path.join(src, sweep), job], stdout=subprocess.PIPE, text=True, check=True).stdout
        case_path = os.path.join(work, job + ".case")
        with open(case_path, "w") as f:
            f.write(case)
        prefix = os.path.join(work, job)
        p = subprocess.run([gp_dem, "run", case_path, "--out", prefix], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                           env=dict(os.environ, OMP_NUM_THREADS="1"))
        if p.returncode != 0:
            failures.append(f"{job}: gp_dem exited {p.returncode}: {p.stderr[-400:]}")
            continue
        got = json.load(open(prefix + ".result.json"))
        if got["case_hash"] != committed["case_hash"]:
            failures.append(f"{job}: case hash {got['case_hash']}, the committed run's {committed['case_hash']}: the sweep or the "
                            "case's resolution changed")
        diffs = [f"{k} {got[k]!r} against {committed[k]!r}" for k in FIELDS if got[k] != committed[k]]
        diffs += [f"{k} {got['run'][k]!r} against {committed['run'][k]!r}" for k in RUN_FIELDS if got["run"][k] != committed["run"][k]]
        if diffs:
            failures.append(f"{job} (committed by {committed['code_version']}): " + "; ".join(diffs))
        else:
            print(f"{job}: the committed result bit for bit ({committed['run']['steps']} steps, g = {got['g_omega']:.6f})")
    for f in failures:
        print("FAIL:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
