#!/usr/bin/python3
"""Regenerates docs/validation/experiments.csv from the calibrated model's result files.

usage: scripts/experiments_csv.py [RUNS_DIR [DENDRITE_DIR [LOW_ST_DIR]]] > docs/validation/experiments.csv

The defaults are the scene and clump the tables use (docs/validation.md sections 10-11): RUNS_DIR
runs/experiments_periodic (spheres) and DENDRITE_DIR runs/experiments_periodic_1002 (dendrites,
1002 volume-matched contact spheres), made by `gp_dem run` on the cases of
precompute/cases/experiments/make_case.sh with LATERAL=periodic. The walled scene of sections 9-10:
`scripts/experiments_csv.py runs/experiments runs/experiments_vol > docs/validation/experiments_walled.csv`
(runs/experiments runs/experiments: the inscribed spheres of section 9).
The liquids whose St is below 10 (glycerol, glycerol-water) are read from LOW_ST_DIR, runs/nosleep
by default: the same cases without sleeping, the tables' protocol below St = 10 (docs/validation.md
section 13); give LOW_ST_DIR as "-" to read them from RUNS_DIR and DENDRITE_DIR too (the default
when RUNS_DIR is given).
One row per shape (sphere, dendrite45) and fluid (glycerol, glycerol_water, water, air):
st is Eq. 9 on the case's own grain and fluid (Eq. A2 in air), g_dem the mean over the seeds,
g_dem_sd their standard deviation (n_runs >= 2) or, for a single run, its bootstrap standard
error over the Voronoi cells in Omega; g_exp the paper's numbers (Sec. V B: the lowest and highest
St of each shape; none in the text for the other two fluids). fitted = yes for the two rows the
friction and the dry restitution were fitted on.
"""
import glob
import json
import math
import os
import re
import sys

import run_rules

runs = sys.argv[1] if len(sys.argv) > 1 else "runs/experiments_periodic"
dendrite_runs = sys.argv[2] if len(sys.argv) > 2 else "runs/experiments_periodic_1002"
low_st_runs = sys.argv[3] if len(sys.argv) > 3 else ("runs/nosleep" if len(sys.argv) == 1 else "-")
low_st_fluids = ("glycerol", "glycerol_water")
# Olmedilla et al., Phys. Rev. E 97, 012910 (2018), Sec. V B.
experiment = {("sphere", "glycerol"): (0.575, 0.008), ("sphere", "air"): (0.628, 0.011),
              ("dendrite45", "glycerol"): (0.397, 0.012), ("dendrite45", "air"): (0.468, 0.018)}
fitted = {("sphere", "glycerol"), ("sphere", "air")}
print("shape,fluid,st,g_dem,g_dem_sd,n_runs,g_exp,g_exp_err,fitted")
for shape in ("sphere", "dendrite45"):
    for fluid in ("glycerol", "glycerol_water", "water", "air"):
        g, se, st = [], [], None
        where = dendrite_runs if shape == "dendrite45" else runs
        if fluid in low_st_fluids and low_st_runs != "-":
            where = low_st_runs
        for path in sorted(glob.glob(os.path.join(where, f"{shape}_{fluid}_s*.result.json"))):
            if not re.search(rf"{shape}_{fluid}_s\d+\.result\.json$", path):
                continue
            with open(path) as f:
                r = json.load(f)
            if not run_rules.counts(path, r):
                sys.exit(f"{path}: {run_rules.why(path)}: not a packing")
            g.append(r["g_omega"])
            se.append(r["g_omega_bootstrap_se"])
            st = r["groups"]["stokes_number"]
        ge, gee = experiment.get((shape, fluid), ("", ""))
        if not g:
            print(f"{shape},{fluid},,,,0,{ge},{gee},{'yes' if (shape, fluid) in fitted else 'no'}")
            continue
        n = len(g)
        mean = sum(g) / n
        sd = math.sqrt(sum((x - mean) ** 2 for x in g) / (n - 1)) if n > 1 else se[0]
        print(f"{shape},{fluid},{st:.4g},{mean:.4f},{sd:.4f},{n},{ge},{gee},{'yes' if (shape, fluid) in fitted else 'no'}")
