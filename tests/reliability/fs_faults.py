#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""Every writer under file-system faults (docs/reliability.md, "File-system faults").

Each writer (gp_dem's checkpoint, result and trace; gp_sweep's results and table; the `grainpack
table correlation` command; mushy1d's profiles, bed history and verification table) is run
  - with the shim fault_shim.so failing its Nth write, fsync, rename or open for writing with
    ENOSPC or EIO (N swept over the calls a clean run makes),
  - on a full file system (a 64 KiB tmpfs filled up), on a read-only one, and with its folder
    removed (for the long-running writers, while they run),
and must then exit non-zero with a message that names a file under its folder, leave no
temporary file and no file a reader would take for whole but is not; run again without the fault
(resumed, for the DEM and the sweep), it must give what an uninterrupted run gives.

  fs_faults.py SHIM GP_DEM GP_SWEEP GRAINPACK MUSHY1D SOURCE_DIR WORK_DIR [--quick]
"""
import json
import os
import re
import shutil
import subprocess
import sys
import time

SHIM, DEM, SWEEP, CLI, DEMO, SRC, WORK = [os.path.abspath(a) for a in sys.argv[1:8]]
QUICK = "--quick" in sys.argv
FAILURES = []
ENV = dict(os.environ, OMP_NUM_THREADS="1")

DEM_CASE = """shape = sphere
n_grains = 60
d_env_m = 0.007
density_kg_m3 = 1400
domain_m = 0.035 0.035 0.1
max_time_s = {t}
vtk = false
checkpoint_wall_s = 0.02
trace_every_s = 0.05
omega_d = 0.5 4.5 0.5 4.5 0.5 2
"""


def fail(what):
    FAILURES.append(what)
    print("FAIL:", what)


def run(cmd, cwd, env=None, timeout=300):
    p = subprocess.run(cmd, cwd=cwd, env=env or ENV, capture_output=True, text=True, timeout=timeout)
    return p.returncode, p.stdout + p.stderr


# --- the writers -----------------------------------------------------------------------------
class Writer:
    """One program writing into a folder: set up, run, judge what it left, compare with a clean run."""
    name = ""
    resumes = False  # True: run again in the same folder, it goes on from what is there

    def setup(self, d):
        pass

    def command(self, d):
        raise NotImplementedError

    def outputs(self, d):
        """Files the writer leaves that a reader would take for whole (name -> path)."""
        return {f: os.path.join(d, f) for f in sorted(os.listdir(d)) if not f.endswith((".case", ".sweep"))}

    def is_whole(self, path):
        return True

    def same(self, d, ref):
        """None if the results in d equal those in ref, else what differs."""
        mine, theirs = self.outputs(d), self.outputs(ref)
        if sorted(mine) != sorted(theirs):
            return f"files {sorted(mine)} against {sorted(theirs)}"
        for f in mine:
            if self.compared(f) and open(mine[f], "rb").read() != open(theirs[f], "rb").read():
                return f"{f} differs"
        return None

    def compared(self, name):
        return True


def trace_whole(path):
    text = open(path).read()
    return text.endswith("\n") and all(l.startswith("#") or len(l.split()) == 8 for l in text.splitlines())


def dem_file_whole(path):
    """A DEM result (JSON) or g(t) trace that a reader would take for whole is whole."""
    if path.endswith(".json"):
        return json_whole(path)
    if path.endswith(".tsv"):
        return trace_whole(path)
    return True


def json_whole(path):
    try:
        json.load(open(path))
        return True
    except ValueError:
        return False


def same_result(a, b, name):
    """None if two DEM results agree in g, steps and simulated time, else what differs."""
    mine = (a["g_omega"], a["run"]["steps"], a["run"]["sim_time_s"])
    theirs = (b["g_omega"], b["run"]["steps"], b["run"]["sim_time_s"])
    return None if mine == theirs else f"{name}: g, steps, time {mine} against {theirs}"


class DemRun(Writer):
    name = "gp_dem run (checkpoint, trace, result)"
    resumes = True

    def __init__(self, sim_time=0.25):
        self.sim_time = sim_time

    def setup(self, d):
        open(os.path.join(d, "k.case"), "w").write(DEM_CASE.format(t=self.sim_time))

    def command(self, d):
        return [DEM, "run", "k.case"]

    def outputs(self, d):
        out = super().outputs(d)
        out.pop("k.ckpt", None)  # the checkpoint of a run still going: read only by a resume
        return out

    def is_whole(self, path):
        return dem_file_whole(path)

    def same(self, d, ref):
        for f in ("k.trace.tsv",):
            if open(os.path.join(d, f)).read() != open(os.path.join(ref, f)).read():
                return f + " differs"
        a, b = (json.load(open(os.path.join(x, "k.result.json"))) for x in (d, ref))
        return same_result(a, b, "k.result.json")


class SweepRun(Writer):
    name = "gp_sweep run (results, table)"
    resumes = True

    def setup(self, d):
        # Four small jobs that end at rest (two shapes, two St nodes in a gas): a table of 2 x 2.
        open(os.path.join(d, "base.case"), "w").write(DEM_CASE.format(t=1.0).replace("n_grains = 60", "n_grains = 20")
                                                      .replace("0.035 0.035 0.1", "0.03 0.03 0.05")
                                                      .replace("0.5 4.5 0.5 4.5", "0.5 3.5 0.5 3.5"))
        open(os.path.join(d, "s.sweep"), "w").write(
            "base = base.case\nout_dir = out\ntable = t.v2.csv\nfamily = globular\nreplicas = 1\n"
            "vary = name=ball shape=sphere\nvary = name=glob shape=globular xi=0.6\n"
            "st_node = name=air5 fluid=groups stokes_number=1e5 density_ratio=8e-4 drag_time_s=0\n"
            "st_node = name=air4 fluid=groups stokes_number=1e4 density_ratio=8e-4 drag_time_s=0\n")

    def command(self, d):
        return [SWEEP, "run", "s.sweep"]

    def outputs(self, d):
        out = {}
        for root, _, files in os.walk(d):
            for f in files:
                rel = os.path.relpath(os.path.join(root, f), d)
                if not rel.endswith((".case", ".sweep", ".lock", ".ckpt")):
                    out[rel] = os.path.join(root, f)
        return out

    def is_whole(self, path):
        if path.endswith(".csv"):
            return run([CLI, "table", "validate", path], os.path.dirname(path))[0] == 0
        return dem_file_whole(path)

    def compared(self, name):
        # the results' wall times and the table's date differ from run to run
        return name.endswith(".tsv")

    def same(self, d, ref):
        diff = super().same(d, ref)
        if diff:
            return diff
        for f, p in self.outputs(d).items():
            if f.endswith(".result.json"):
                diff = same_result(json.load(open(p)), json.load(open(os.path.join(ref, f))), f)
                if diff:
                    return diff
        rows = lambda p: [l for l in open(p) if not l.startswith("#")]
        if rows(os.path.join(d, "t.v2.csv")) != rows(os.path.join(ref, "t.v2.csv")):
            return "the table's rows differ"
        return None


class CliTable(Writer):
    name = "grainpack table correlation"

    def command(self, d):
        return [CLI, "table", "correlation", "--o", "eq11.csv"]

    def is_whole(self, path):
        return run([CLI, "table", "validate", path], os.path.dirname(path))[0] == 0


class DemoRun(Writer):
    name = "mushy1d run (profiles, bed history)"

    def setup(self, d):
        shutil.copy(os.path.join(SRC, "demo_solver/cases/verify_m2.case"), d)

    def command(self, d):
        return [DEMO, "run", "verify_m2.case", "--out", ".", "--replace"]

    def outputs(self, d):
        return {f: os.path.join(d, f) for f in sorted(os.listdir(d)) if f.endswith(".csv")}

    def is_whole(self, path):
        lines = open(path).read().split("\n")
        rows = [l for l in lines[1:] if l]
        want = 7 if "profile" in path else 3
        return lines[-1] == "" and all(len(r.split(",")) == want for r in rows) and (
            "profile" not in path or len(rows) == 200)


class DemoVerify(DemoRun):
    name = "mushy1d verify (table)"

    def command(self, d):
        return [DEMO, "verify", "verify_m2.case", "--cells", "50,100", "--out", ".", "--replace"]

    def is_whole(self, path):
        lines = open(path).read().split("\n")
        return lines[-1] == "" and len(lines) == 4

    def compared(self, name):
        return False  # wall times


WRITERS = [DemRun(), SweepRun(), CliTable(), DemoRun(), DemoVerify()]


# --- the checks ------------------------------------------------------------------------------
def fresh(tag, writer, parent=None):
    d = os.path.join(parent or WORK, tag)
    shutil.rmtree(d, ignore_errors=True)
    os.makedirs(d)
    writer.setup(d)
    return d


def judge_failure(writer, d, rc, out, what):
    """A failed run: non-zero, a file under d named, nothing half-written, no temporary left."""
    ok = True
    if rc == 0:
        fail(f"{writer.name}, {what}: exit status 0")
        ok = False
    names = [os.path.basename(p) for p in writer.outputs(d)] + ["k.ckpt", "k.trace.tsv", "k.result.json", "eq11.csv",
                                                                  "bed.csv", "profile_t", "verify.csv", "t.v2.csv", "result.json",
                                                                  "trace.tsv", ".ckpt", ".lock", "out:"]
    if not any(n in out for n in names):
        fail(f"{writer.name}, {what}: the message names no file: {out.strip()[-300:]}")
        ok = False
    for root, _, files in os.walk(d):
        for f in files:
            if ".tmp." in f:
                fail(f"{writer.name}, {what}: temporary {f} left")
                ok = False
    for f, p in writer.outputs(d).items():
        if os.path.exists(p) and not writer.is_whole(p):
            fail(f"{writer.name}, {what}: {f} left half-written")
            ok = False
    return ok


def resume_and_compare(writer, d, ref, what):
    rc, out = run(writer.command(d), d)
    if rc != 0:
        fail(f"{writer.name}, {what}: the run after the fault failed: {out.strip()[-300:]}")
        return
    diff = writer.same(d, ref)
    if diff:
        fail(f"{writer.name}, {what}: after the fault, {diff}")


def counted(count_file):
    return sum(int(l) for l in open(count_file)) if os.path.exists(count_file) else 0


def shim_env(d, call, n, err, count_file):
    if os.path.exists(count_file):
        os.remove(count_file)
    return dict(ENV, LD_PRELOAD=SHIM, GP_FAULT_DIR=d, GP_FAULT_CALL=call, GP_FAULT_N=str(n), GP_FAULT_ERRNO=err,
                GP_FAULT_COUNT=count_file)


def sweep_calls(writer, ref):
    """Nth-call faults of each kind, N over the calls a clean run makes."""
    rows = []
    for call in ("write", "fsync", "rename", "open"):
        d = fresh("count", writer)
        count_file = os.path.join(WORK, "calls.txt")
        rc, out = run(writer.command(d), d, shim_env(d, call, 0, "ENOSPC", count_file))
        calls = counted(count_file)
        if calls == 0:  # a shim not loaded would pass every case below without a fault
            fail(f"{writer.name}: the shim counted no {call} call in a clean run (is {SHIM} loaded?)")
        quick = [1, calls // 2, calls] if isinstance(writer, SweepRun) else [1, 2, 3, calls // 2, calls - 1, calls]
        ns = sorted(set(quick if QUICK else list(range(1, min(calls, 8) + 1)) +
                        list(range(8, calls + 1, max(1, calls // 8))) + [calls]))
        ns = [n for n in ns if n >= 1]
        fired = 0
        for k, n in enumerate(ns):
            err = "ENOSPC" if k % 2 == 0 else "EIO"
            d = fresh(f"{call}{n}", writer)
            rc, out = run(writer.command(d), d, shim_env(d, call, n, err, count_file))
            reached = counted(count_file) >= n
            if not reached:
                if rc != 0:
                    fail(f"{writer.name}, {call} #{n}: failed though the fault never fired: {out.strip()[-200:]}")
                continue
            fired += 1
            if judge_failure(writer, d, rc, out, f"{call} #{n} {err}"):
                resume_and_compare(writer, d, ref, f"{call} #{n} {err}")
            shutil.rmtree(d)
        rows.append((call, calls, fired))
        print(f"  {writer.name}: {call}: {calls} calls in a clean run, faults at {fired} of them checked")
    return rows


def mount_tmpfs(path, size="64k"):
    os.makedirs(path, exist_ok=True)
    return subprocess.run(["mount", "-t", "tmpfs", "-o", f"size={size}", "tmpfs", path], capture_output=True).returncode == 0


def umount(path):
    subprocess.run(["umount", "-l", path], capture_output=True)


def full_disk(writer, ref):
    mnt = os.path.join(WORK, "full")
    if not mount_tmpfs(mnt):
        print(f"  {writer.name}: full disk: SKIPPED (no tmpfs mount here)")
        return "skipped"
    try:
        d = fresh("w", writer, mnt)
        filler = os.path.join(mnt, "filler")
        fd = os.open(filler, os.O_WRONLY | os.O_CREAT)
        try:
            while os.write(fd, b"\0" * 512) > 0:
                pass
        except OSError:
            pass
        os.close(fd)
        rc, out = run(writer.command(d), d)
        ok = judge_failure(writer, d, rc, out, "full disk")
        if any(f.endswith(("result.json", ".v2.csv", "eq11.csv")) for f in writer.outputs(d)):
            fail(f"{writer.name}, full disk: a result file is left")
            ok = False
        os.remove(filler)
        subprocess.run(["mount", "-o", "remount,size=8m", mnt], check=True)  # room for the rest of the run
        if ok:
            resume_and_compare(writer, d, ref, "full disk, then space freed")
        print(f"  {writer.name}: full 64 KiB tmpfs: exit {rc}, {out.strip().splitlines()[-1][:150]}")
        return "ok" if ok else "FAILED"
    finally:
        umount(mnt)


def read_only(writer):
    mnt = os.path.join(WORK, "ro")
    if not mount_tmpfs(mnt, "1m"):
        print(f"  {writer.name}: read-only folder: SKIPPED (no tmpfs mount here)")
        return "skipped"
    try:
        d = fresh("w", writer, mnt)
        subprocess.run(["mount", "-o", "remount,ro", mnt], check=True)
        before = sorted(os.listdir(d))
        rc, out = run(writer.command(d), d)
        ok = judge_failure(writer, d, rc, out, "read-only folder")
        if sorted(os.listdir(d)) != before:
            fail(f"{writer.name}, read-only folder: files changed")
        print(f"  {writer.name}: read-only folder: exit {rc}, {out.strip().splitlines()[-1][:150]}")
        return "ok" if ok else "FAILED"
    finally:
        umount(mnt)


def folder_removed(writer):
    """The output folder removed while the program runs (the DEM and the sweep, which run long
    enough), or between its calls (the shim's ENOENT on open, for the quick writers)."""
    d = fresh("gone", writer)
    if isinstance(writer, (DemRun, SweepRun)):
        sub = os.path.join(d, "out") if isinstance(writer, SweepRun) else d
        p = subprocess.Popen(writer.command(d), cwd=d, env=ENV, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        time.sleep(0.6)
        shutil.rmtree(sub, ignore_errors=True)
        out, _ = p.communicate(timeout=300)
        rc = p.returncode
        if isinstance(writer, DemRun):
            os.makedirs(d, exist_ok=True)
    else:
        rc, out = run(writer.command(d), d, dict(shim_env(d, "open", 1, "ENOSPC", os.path.join(WORK, "calls.txt")),
                                                   GP_FAULT_ERRNO="ENOENT"))
    ok = rc != 0 and re.search(r"(ckpt|trace\.tsv|result\.json|\.csv|out)\b", out) is not None
    if not ok:
        fail(f"{writer.name}, folder removed: exit {rc}: {out.strip()[-300:]}")
    print(f"  {writer.name}: folder removed: exit {rc}, {out.strip().splitlines()[-1][:150] if out.strip() else ''}")
    return "ok" if ok else "FAILED"


def main():
    shutil.rmtree(WORK, ignore_errors=True)
    os.makedirs(WORK)
    for w in WRITERS:
        ref = fresh("ref_" + type(w).__name__, w)
        rc, out = run(w.command(ref), ref)
        if rc != 0:
            fail(f"{w.name}: the clean run failed: {out[-300:]}")
            continue
        print(w.name)
        sweep_calls(w, ref)
        full_disk(w, ref)
        read_only(w)
        if isinstance(w, DemRun):
            long = DemRun(sim_time=2.0)
            folder_removed(long)
        else:
            folder_removed(w)
    print(f"{len(FAILURES)} failure(s)")
    return 1 if FAILURES else 0


if __name__ == "__main__":
    sys.exit(main())
