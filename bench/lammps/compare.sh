#!/bin/sh
# Times gp_dem and Debian's LAMMPS side by side on the same grains and initial positions.
# usage: bench/lammps/compare.sh BUILD_DIR WORK_DIR     (needs: apt-get install lammps)
set -eu
build=$(realpath "$1"); work=$2; here=$(realpath "$(dirname "$0")"); decks=$(realpath "$here/../../../shared/peers/lammps")
mkdir -p "$work" && cd "$work"
"$build/precompute/gp_dem" lammps-data "$here/spheres_match.case" data.spheres
"$build/precompute/gp_dem" lammps-data "$here/clumps_match.case" data.clumps
for np in 1 2; do
  echo "== LAMMPS spheres, $np rank(s), 20000 steps"
  /usr/bin/time -f "wall %e s" mpirun --allow-run-as-root --oversubscribe -np $np lmp -in "$decks/in.spheres.lmp" -var NP $np -var nmax 20000 -log none -screen none
  echo "== gp_dem spheres, $np thread(s), 20000 steps"
  rm -f s$np.result.json s$np.ckpt
  OMP_NUM_THREADS=$np /usr/bin/time -f "wall %e s" "$build/precompute/gp_dem" run "$here/spheres_match.case" --out s$np 2>&1 | tail -2
  echo "== LAMMPS clumps, $np rank(s), 10000 steps"
  /usr/bin/time -f "wall %e s" mpirun --allow-run-as-root --oversubscribe -np $np lmp -in "$decks/in.clumps.lmp" -var DATA data.clumps -var TAG c -var NP $np -var nmax 10000 -log none -screen none
  echo "== gp_dem clumps, $np thread(s), 10000 steps"
  rm -f c$np.result.json c$np.ckpt
  OMP_NUM_THREADS=$np /usr/bin/time -f "wall %e s" "$build/precompute/gp_dem" run "$here/clumps_match.case" --out c$np 2>&1 | tail -2
  echo "== gp_dem clumps, calibrated liquid model, $np thread(s), 10000 steps"
  rm -f k$np.result.json k$np.ckpt
  OMP_NUM_THREADS=$np /usr/bin/time -f "wall %e s" "$build/precompute/gp_dem" run "$here/clumps_calibrated.case" --out k$np 2>&1 | tail -2
done
