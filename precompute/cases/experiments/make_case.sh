#!/bin/sh
# Prints a case file for one of the paper's packing experiments (Sec. IV: grains of Sec. IV B,
# fluids of Table III) with the calibrated liquid model's parameters:
#   make_case.sh SHAPE FLUID FRICTION RESTITUTION_DRY SEED [N_GRAINS] > CASE
# SHAPE: sphere | dendrite45; FLUID: glycerol | glycerol_water | water | air.
# Scene (docs/validation.md §9): a 10 d x 10 d box with frictional semirigid walls, Omega 2.5 d
# from the walls and 2 d above the floor; the grains start as a suspension just above the bed,
# at their single-grain settling speed (liquids), or after a 0.5 m free fall (air, Eq. A2's h).
# Stiffness: a resting grain's weight less buoyancy compresses a contact by ~1/5000 d
# (kn d / W' = 5000), stiffer in air where the impact speed sets it.
set -eu
shape=$1 fluid=$2 mu=$3 edry=$4 seed=$5
case $shape in
  sphere) d=5.92e-3 rho=1391; n=${6:-800}; grain="shape = sphere" ;;
  dendrite45) d=7.70e-3 rho=1484; n=${6:-500}; grain="shape = dendrite
theta_deg = 45
n_spheres = 527" ;;
  *) echo "unknown shape $shape" >&2; exit 2 ;;
esac
# fluid: kn (N/m) and sleep / wake speeds (m/s), ~1 % and 5 % of the impact speed scale
case $fluid in
  glycerol) rf=1262; sleep=2e-5; wake=1e-4; tmax=300; fill_phi=0.30; release="release = terminal" ;;
  glycerol_water) rf=1201; sleep=4e-4; wake=2e-3; tmax=100; fill_phi=0.30; release="release = terminal" ;;
  water) rf=1000; sleep=2e-3; wake=1e-2; tmax=30; fill_phi=0.30; release="release = terminal" ;;
  air) rf=1.2; sleep=2e-3; wake=2e-2; tmax=10; fill_phi=0.12; release="release = free_fall
release_drop_m = 0.5" ;;
  *) echo "unknown fluid $fluid" >&2; exit 2 ;;
esac
[ "$shape" = dendrite45 ] && fill_phi=$(echo "$fill_phi" | awk '{print ($1 > 0.12 ? 0.12 : $1)}')
awk -v d=$d -v rho=$rho -v rf=$rf -v n=$n -v fill_phi=$fill_phi -v fluid=$fluid -v shape=$shape 'BEGIN {
  pi = 3.141592653589793; V = pi / 6 * d^3; L = 10 * d
  W = (rho - rf) * V * 9.81
  kn = 5000 * W / d
  if (fluid == "air") kn = (shape == "sphere") ? 3e4 : 1e5
  fill = n * V / (fill_phi * L * L)
  printf "d_env_m = %s\ndensity_kg_m3 = %s\nn_grains = %d\ndomain_m = %.6g %.6g %.6g\nfill_height_m = %.6g\nkn_n_m = %.4g\n", d, rho, n, L, L, fill + 0.05, fill, kn
}'
cat <<EOT
$grain
fluid = $fluid
$release
friction = $mu
wall_friction = $mu
restitution = $edry
seed = $seed
sleep_speed_m_s = $sleep
wake_speed_m_s = $wake
max_time_s = $tmax
stop_scope = omega
omega_d = 2.5 7.5 2.5 7.5 2 5
max_overlap_fraction = 0.5
vtk = false
trace_every_s = $(awk -v t=$tmax 'BEGIN{print t/100}')
EOT
