#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""Reference trajectories of the DEM: runs each short case of reference.json with gp_dem on its
number of threads and compares the steps, the simulated time, g in Omega (exactly: the same
numbers, not the same statistics) and the hash of the final state of every grain with the recorded
values. Any change of what the DEM computes changes the hash.

  check.py GP_DEM WORKDIR            compare (exit 1 naming every case that differs)
  check.py GP_DEM WORKDIR --record   rewrite reference.json from this build (only when a change of
                                     the trajectories is intended, and say so in the commit)
  check.py GP_DEM WORKDIR --only NAME[,NAME]   a subset
"""
import json
import os
import shutil
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
REFERENCE = os.path.join(HERE, "reference.json")
FIELDS = ("status", "steps", "sim_time_s", "g_omega", "final_state_hash")


def run_one(gp_dem, workdir, entry):
    prefix = os.path.join(workdir, entry["name"])
    for ext in (".result.json", ".ckpt", ".final.ckpt"):
        if os.path.exists(prefix + ext):
            os.remove(prefix + ext)
    env = dict(os.environ, OMP_NUM_THREADS=str(entry["threads"]))
    t0 = time.monotonic()
    p = subprocess.run([gp_dem, "run", os.path.join(HERE, entry["case"]), "--out", prefix], env=env,
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    wall = time.monotonic() - t0
    if p.returncode != 0:
        return None, wall, "gp_dem exited %d: %s" % (p.returncode, p.stderr.strip()[-400:])
    with open(prefix + ".result.json") as f:
        r = json.load(f)
    got = {
        "status": r["status"],
        "steps": r["run"]["steps"],
        "sim_time_s": r["run"]["sim_time_s"],
        "g_omega": r["g_omega"],
        "final_state_hash": r["run"]["final_state_hash"],
        "threaded_steps": r["run"]["threaded_steps"],
    }
    return got, wall, None


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    gp_dem, workdir = sys.argv[1], sys.argv[2]
    record = "--record" in sys.argv
    only = None
    if "--only" in sys.argv:
        only = set(sys.argv[sys.argv.index("--only") + 1].split(","))
    with open(REFERENCE) as f:
        ref = json.load(f)
    os.makedirs(workdir, exist_ok=True)
    failures = []
    for entry in ref["cases"]:
        if only and entry["name"] not in only:
            continue
        got, wall, err = run_one(gp_dem, workdir, entry)
        if err:
            failures.append("%s: %s" % (entry["name"], err))
            print("%-45s FAILED TO RUN (%.1f s)" % (entry["name"], wall))
            continue
        # A case meant for two threads must have run its loops on them.
        if entry["threads"] > 1 and got["threaded_steps"] == 0:
            failures.append("%s: ran no step on the threads (threaded_steps = 0)" % entry["name"])
        if record:
            entry["expect"] = {k: got[k] for k in FIELDS}
            print("%-45s recorded (%.1f s): %s" % (entry["name"], wall, entry["expect"]))
            continue
        diffs = ["%s %r, recorded %r" % (k, got[k], entry["expect"][k]) for k in FIELDS if got[k] != entry["expect"][k]]
        print("%-45s %s (%.1f s)" % (entry["name"], "differs" if diffs else "same", wall))
        if diffs:
            failures.append("%s: %s" % (entry["name"], "; ".join(diffs)))
    if record:
        with open(REFERENCE, "w") as f:
            json.dump(ref, f, indent=2)
            f.write("\n")
    if failures:
        print("\n".join(["the DEM's trajectories changed:"] + failures), file=sys.stderr)
        return 1
    shutil.rmtree(workdir, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
