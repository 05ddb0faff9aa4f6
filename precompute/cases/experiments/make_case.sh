#!/bin/sh
# Prints a case file for one of the paper's packing experiments (Sec. IV: grains of Sec. IV B,
# fluids of Table III) with the calibrated liquid model's parameters:
#   make_case.sh SHAPE FLUID FRICTION RESTITUTION_DRY SEED [N_GRAINS] > CASE
# SHAPE: sphere | dendrite45; FLUID: glycerol | glycerol_water | water | air.
# Scene (docs/validation.md §9): a 10 d x 10 d box with frictional semirigid walls, Omega 2.5 d
# from the walls; the grains start as a suspension just above the bed,
# at their single-grain settling speed (liquids), or after a 0.5 m free fall (air, Eq. A2's h).
# Stiffness: the larger of a static and an impact criterion. Static: a resting grain's weight
# less buoyancy compresses a contact by 1/5000 d (kn d / W' = 5000). Impact: the overlap at the
# impact speed v (v_sed of Eq. A1, `grainpack table-ii`, or 3.13 m/s after the 0.5 m fall in
# air) stays that of kn = 3e4 N/m (spheres) or 4e5 N/m (dendrites: tip contacts, small
# spheres) at 3.13 m/s, i.e. kn = k_air (v / 3.13)^2; it sets kn in air and for dendrites in water.
# From the environment: N_SPHERES (dendrite contact spheres, default 527) and SPHERE_INSET
# (default 1, inscribed; volume: docs/validation.md §10), and the speed levers of
# docs/benchmarks.md §7, STATIC_STIFFNESS (kn d / W', default 5000) and DT_FRACTION (time step
# over the shortest contact time, default gp_dem's 0.05), FREE_FLIGHT_STEPS (multirate stepping,
# default 1 = off; docs/benchmarks.md §7 measures 32). LATERAL=periodic: the bulk scene of
# docs/validation.md §11, a 6 d x 6 d box with lateral periodic boundaries and 0.36 of the grains
# (the same bed height), Omega the whole width.
set -eu
static=${STATIC_STIFFNESS:-5000}
shape=$1 fluid=$2 mu=$3 edry=$4 seed=$5
# Omega: 2 to 5 d above the floor for the spheres (bed ~7 d); 1.5 to 3.5 d for the 500 dendrites,
# whose bed is 4.5 d tall at g = 0.55 (the densest, in air).
case $shape in
  sphere) d=5.92e-3 rho=1391; n=${6:-800}; omega="2.5 7.5 2.5 7.5 2 5"; grain="shape = sphere" ;;
  dendrite45) d=7.70e-3 rho=1484; n=${6:-500}; omega="2.5 7.5 2.5 7.5 1.5 3.5"; grain="shape = dendrite
theta_deg = 45
n_spheres = ${N_SPHERES:-527}"
    [ -n "${SPHERE_INSET:-}" ] && grain="$grain
sphere_inset = $SPHERE_INSET" ;;
  *) echo "unknown shape $shape" >&2; exit 2 ;;
esac
# fluid: kn (N/m) and sleep / wake speeds (m/s), ~1 % and 5 % of the impact speed scale
case $fluid in
  glycerol) rf=1262; vs=0.00208; vd=0.00602; sleep=2e-5; wake=1e-4; tmax=300; fill_phi=0.30; release="release = terminal" ;;
  glycerol_water) rf=1201; vs=0.0444; vd=0.0846; sleep=4e-4; wake=2e-3; tmax=100; fill_phi=0.30; release="release = terminal" ;;
  water) rf=1000; vs=0.2515; vd=0.3256; sleep=2e-3; wake=1e-2; tmax=30; fill_phi=0.30; release="release = terminal" ;;
  air) rf=1.2; vs=3.13; vd=3.13; sleep=2e-3; wake=2e-2; tmax=10; fill_phi=0.12; release="release = free_fall
release_drop_m = 0.5" ;;
  *) echo "unknown fluid $fluid" >&2; exit 2 ;;
esac
[ "$shape" = dendrite45 ] && fill_phi=$(echo "$fill_phi" | awk '{print ($1 > 0.12 ? 0.12 : $1)}')
width=10
if [ "${LATERAL:-walls}" = periodic ]; then
  width=6
  n=$(awk -v n=$n 'BEGIN{printf "%d", n * 0.36 + 0.5}')
  omega=$(echo "$omega" | awk '{print "0 6 0 6", $5, $6}')
fi
v=$vs; [ "$shape" = dendrite45 ] && v=$vd
awk -v static=$static -v v=$v -v d=$d -v rho=$rho -v rf=$rf -v n=$n -v fill_phi=$fill_phi -v fluid=$fluid -v shape=$shape -v width=$width 'BEGIN {
  pi = 3.141592653589793; V = pi / 6 * d^3; L = width * d
  W = (rho - rf) * V * 9.81
  kn = static * W / d
  k_dyn = ((shape == "sphere") ? 3e4 : 4e5) * (v / 3.13)^2
  if (k_dyn > kn) kn = k_dyn
  fill = n * V / (fill_phi * L * L)
  printf "d_env_m = %s\ndensity_kg_m3 = %s\nn_grains = %d\ndomain_m = %.6g %.6g %.6g\nfill_height_m = %.6g\nkn_n_m = %.4g\n", d, rho, n, L, L, fill + 0.05, fill, kn
}'
[ "${LATERAL:-walls}" = periodic ] && echo "lateral = periodic"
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
omega_d = $omega
max_overlap_fraction = 0.5
vtk = false
trace_every_s = $(awk -v t=$tmax 'BEGIN{print t/100}')
EOT
[ -n "${DT_FRACTION:-}" ] && echo "dt_fraction = $DT_FRACTION"
[ -n "${FREE_FLIGHT_STEPS:-}" ] && echo "free_flight_steps = $FREE_FLIGHT_STEPS"
true
