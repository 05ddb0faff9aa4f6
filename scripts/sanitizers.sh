#!/bin/sh
# Sanitizer builds of the library, the command-line tools and the demo, and their tests
# (docs/reliability.md): ThreadSanitizer on the unit tests (shared table handles used from many
# threads), without the CPU dispatch (the target_clones resolver runs before TSan's runtime is
# up); AddressSanitizer with UndefinedBehaviorSanitizer on the unit, physics, demo and DEM tests
# (the DEM's, with OpenMP on two threads, ~2-6 min).
#   scripts/sanitizers.sh [tsan|asan|all|suite]
# suite (a campaign, not in CI: ~40 min on 2 cores): AddressSanitizer + UBSan over the whole ctest
# suite in build-asan-suite/, the command-line programs and regression scripts included, but the
# tests that preload a fault shim or install the tree (reliability.*, consumer.*).
# GP_SANITIZER_PLANT=race|heap_overflow|use_after_free|signed_overflow|leak builds and runs only
# tests/reliability/planted_fault_test.cpp with that fault, through the same stages, in
# build-{tsan,asan}-plant/: tests/reliability/sanitizers_fail.sh checks that each fails the script.
set -eu
cd "$(dirname "$0")/.."
which=${1:-all}
plant=${GP_SANITIZER_PLANT:-}
common="-DCMAKE_BUILD_TYPE=RelWithDebInfo -DGRAINPACK_BUILD_BENCH=OFF -DGRAINPACK_BUILD_FORTRAN=OFF -DGRAINPACK_BUILD_PYTHON=OFF"
suffix=""
[ -n "$plant" ] && { common="$common -DGRAINPACK_PLANTED_FAULT=$plant"; suffix="-plant"; }
# The flags go in through the environment, which a first configure reads (CFLAGS, CXXFLAGS, LDFLAGS).
configure() {
  dir=$1 san=$2
  shift 2
  rm -rf "$dir"
  # shellcheck disable=SC2086
  CFLAGS="$san" CXXFLAGS="$san" LDFLAGS="$san" cmake -S . -B "$dir" $common "$@" > /dev/null
}
# Builds the test programs and runs each; the first that fails (a sanitizer report exits
# non-zero) stops the script with its status. With a planted fault only its test is built.
run_tests() {
  dir=$1
  shift
  [ -n "$plant" ] && set -- planted_fault_test
  cmake --build "$dir" -j2 --target "$@"
  for t in "$@"; do
    echo "sanitizers: $dir/tests/$t"
    "$dir/tests/$t" --gtest_brief=1 || { status=$?; echo "sanitizers: $t FAILED under $dir (exit status $status)" >&2; exit "$status"; }
  done
}
if [ "$which" = tsan ] || [ "$which" = all ]; then
  configure "build-tsan$suffix" "-fsanitize=thread" -DGRAINPACK_CPU_DISPATCH=OFF -DGRAINPACK_BUILD_PRECOMPUTE=OFF
  export TSAN_OPTIONS="halt_on_error=1"
  run_tests "build-tsan$suffix" unit_tests
fi
if [ "$which" = asan ] || [ "$which" = all ]; then
  configure "build-asan$suffix" "-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
  export ASAN_OPTIONS="detect_leaks=1" UBSAN_OPTIONS="print_stacktrace=1" OMP_NUM_THREADS=2
  run_tests "build-asan$suffix" unit_tests physics_tests demo_tests dem_tests
fi
if [ "$which" = suite ]; then
  configure build-asan-suite "-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
  cmake --build build-asan-suite -j2
  # Open MPI's own allocations at MPI_Init are never freed: suppressed by library (its plugins
  # kept loaded, and slow unwinding, so that the leak stacks reach those libraries).
  OMPI_MCA_mca_base_component_disable_dlclose=1 LSAN_OPTIONS="suppressions=$PWD/scripts/lsan_openmpi.supp" \
    ASAN_OPTIONS="detect_leaks=1:fast_unwind_on_malloc=0" UBSAN_OPTIONS="print_stacktrace=1" \
    ctest --test-dir build-asan-suite -j2 --output-on-failure -E '^(reliability|consumer)\.' --timeout 1800 ${GP_SANITIZER_CTEST_ARGS:-}
fi
echo "sanitizers: $which passed"
