"""Which finished DEM runs count, as gp_dem decides it: the rule has one owner, in C++
(precompute/dem/run_rules.hpp, applied by gp_sweep), and scripts ask `gp_dem judge` for it
instead of restating it. The gp_dem used is $GP_DEM, else build/precompute/gp_dem under the
repository root."""
import json
import os
import subprocess

_ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
_verdicts = {}


def gp_dem():
    return os.environ.get("GP_DEM") or os.path.join(_ROOT, "build", "precompute", "gp_dem")


def verdicts(result_paths):
    """gp_dem judge's verdict of each result file: {path: {"counts", "g", "g_se", "status", "why", ...}}."""
    todo = [p for p in result_paths if p not in _verdicts]
    for k in range(0, len(todo), 200):
        batch = todo[k:k + 200]
        p = subprocess.run([gp_dem(), "judge"] + batch, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        if p.returncode != 0:
            raise SystemExit(f"{gp_dem()} judge failed: {p.stderr.strip()}")
        for path, line in zip(batch, p.stdout.splitlines()):
            _verdicts[path] = json.loads(line)
    return {p: _verdicts[p] for p in result_paths}


def counts(result_path, r=None):
    """True when the run of result_path counts (r, its parsed JSON, is not needed any more)."""
    return verdicts([result_path])[result_path]["counts"]


def why(result_path):
    """Why the run of result_path does not count ('' when it does)."""
    return verdicts([result_path])[result_path].get("why", "")
