#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""Dynamic similarity: with scaling = grain every input of a case is in the grain's own units, so
two realisations of one set of groups (St, density ratio, friction, restitution) with grains a
quarter the size (rho_s d a quarter; times and speeds then halve, exactly in binary) are the same
dimensionless run: the same status and steps, and g within 1e-9, also when the run stops at its time
limit. Two pairs: a liquid (St = 30, the impact stiffness setting kn, the limit max_time_tau) and
a gas after a free fall (St = 1e5, the sleep and wake caps and the time floor of the auto rules).
The control: the same pairs with scaling = physical (stiffness in N/m, caps in m/s, floor in s)
must differ, or the test could not tell.

  similarity.py GP_DEM WORK_DIR"""
import json
import os
import shutil
import subprocess
import sys

COMMON = """shape = sphere
n_grains = 40
density_kg_m3 = 1484
domain_d = 5.2 5.2 {height}
fill_fraction = 0.12
fluid = groups
friction = 0.2
wall_friction = 0.2
restitution = 0.9
kn_n_m = auto
sleep_speed_m_s = auto
wake_speed_m_s = auto
trace_every_s = auto
omega_d = 1 4 1 4 0.3 1.0
max_overlap_fraction = 0.8
seed = 3
vtk = false
"""
PAIRS = {
    "liquid": "stokes_number = 30\ndensity_ratio = 0.85\nrelease = terminal\nmax_time_tau = 30\n",
    "gas": "stokes_number = 1e5\ndensity_ratio = 8.1e-4\nrelease = free_fall\nrelease_drop_d = 65\nmax_time_s = auto\n",
}
# kn's impact term: kn_impact_ratio rho_s d v^2 (grain), kn_impact_n_m (v / 3.13 m/s)^2 (physical).
STIFFNESS = {"liquid": {"grain": "scaling = grain\nkn_impact_ratio = 5000\n", "physical": "kn_impact_n_m = 1e5\n"},
             "gas": {"grain": "scaling = grain\nkn_impact_ratio = 200\n", "physical": "kn_impact_n_m = 4e3\n"}}
HEIGHT = {"liquid": 39, "gas": 39}
SIZES = {"d": 7.7e-3, "d/4": 1.925e-3}


def run(gp_dem, work, name, text):
    path = os.path.join(work, name + ".case")
    with open(path, "w") as f:
        f.write(text)
    p = subprocess.run([gp_dem, "run", path], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                       env=dict(os.environ, OMP_NUM_THREADS="1"))
    if p.returncode != 0:
        sys.exit(f"{name}: gp_dem exited {p.returncode}: {p.stderr[-400:]}")
    r = json.load(open(os.path.join(work, name + ".result.json")))
    return r["status"], r["run"]["steps"], r["g_omega"], float(r["resolved_inputs"]["kn_n_m"])


def main():
    gp_dem, work = sys.argv[1:3]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    failures = []
    for pair, keys in PAIRS.items():
        for scaling, stiff in STIFFNESS[pair].items():
            got = {}
            for size, d in SIZES.items():
                text = COMMON.format(height=HEIGHT[pair]) + f"d_env_m = {d!r}\n" + keys + stiff
                got[size] = run(gp_dem, work, f"{pair}_{scaling}_{size.replace('/', '_')}", text)
            (sa, na, ga, ka), (sb, nb, gb, kb) = got["d"], got["d/4"]
            same = sa == sb and na == nb and abs(ga - gb) <= 1e-9 * ga
            print(f"{pair}, scaling = {scaling}: d: {sa} {na} steps g = {ga:.12f} (kn {ka:.6g} N/m); "
                  f"d/4: {sb} {nb} steps g = {gb:.12f} (kn {kb:.6g} N/m)")
            if scaling == "grain" and not same:
                failures.append(f"{pair}: the two realisations differ with scaling = grain")
            if scaling == "grain" and pair == "liquid" and sa != "time_limit":
                failures.append(f"{pair}: status {sa}, want time_limit (the case must stop at its limit)")
            if scaling == "physical" and same:
                failures.append(f"{pair}: the control with scaling = physical gives the same run: the test cannot tell")
    for f in failures:
        print("FAIL:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
