"""Which finished DEM runs count: the rule gp_sweep applies (precompute/sweep.cpp, run_counts),
shared by the scripts that read result files (experiments_csv.py, plot_table_sweep.py)."""
import os

MAX_AWAKE_AT_TIME_LIMIT = 0.05
PLATEAU_WINDOW = 0.2


def plateau_drift(result_path, g_final):
    """g_omega's change over the last fifth of the run's trace (NaN without one)."""
    rows = []
    trace = result_path[: -len(".result.json")] + ".trace.tsv"
    if os.path.exists(trace):
        with open(trace) as f:
            for line in f:
                if line.strip() and not line.startswith("#"):
                    v = line.split()
                    rows.append((float(v[0]), float(v[4])))
    if len(rows) < 5:
        return float("nan")
    t_from = (1 - PLATEAU_WINDOW) * rows[-1][0]
    return next(g_final - g for t, g in rows if t >= t_from)


def counts(result_path, r):
    """True when run r (its result JSON, read from result_path) counts: at rest, or at its time
    limit with at most 5 % of its grains awake or with g_omega on a plateau (drift over the last
    fifth within its bootstrap standard error)."""
    if r["status"] in ("equilibrium", "omega_equilibrium"):
        return True
    if r["status"] != "time_limit":
        return False
    inputs = r.get("resolved_inputs", r.get("inputs", {}))
    if r["run"].get("awake_at_stop", 0) <= MAX_AWAKE_AT_TIME_LIMIT * float(inputs["n_grains"]):
        return True
    return abs(plateau_drift(result_path, r["g_omega"])) <= r["g_omega_bootstrap_se"]
