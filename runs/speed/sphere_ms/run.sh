#!/bin/sh
# Density scaling on the sphere glycerol calibration case (runs/nosleep/sphere_glycerol_s?):
# one thread a run, one core. run.sh CORE CASE... (names without .case; from the repository root)
RUN_DIR=runs/speed/sphere_ms exec sh runs/speed/nosleep180/run_dt.sh "$@"
