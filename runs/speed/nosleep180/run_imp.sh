#!/bin/sh
# Implicit dashpots (implicit_dashpot = true) against the explicit reference (ff32_k5000_s?),
# one thread per run: run_imp.sh CORE CASE...   (names without .case; from the repository root)
core=$1; shift
cd runs/speed/nosleep180 || exit 1
for c in "$@"; do
  [ -f $c.result.json ] && continue
  OMP_NUM_THREADS=1 taskset -c $core /usr/bin/time -v ../../../build/precompute/gp_dem run $c.case --out $c 2> $c.time.txt
done
