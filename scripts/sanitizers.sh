#!/bin/sh
# Sanitizer builds of the library, the command-line tools and the demo, and their tests
# (docs/reliability.md): ThreadSanitizer on the unit tests (shared table handles used from many
# threads), without the CPU dispatch (the target_clones resolver runs before TSan's runtime is
# up); AddressSanitizer with UndefinedBehaviorSanitizer on the unit, physics, demo and DEM tests
# (the DEM's, with OpenMP on two threads, ~2-6 min).
#   scripts/sanitizers.sh [tsan|asan|all]
set -eu
cd "$(dirname "$0")/.."
which=${1:-all}
common="-DCMAKE_BUILD_TYPE=RelWithDebInfo -DGRAINPACK_BUILD_BENCH=OFF -DGRAINPACK_BUILD_FORTRAN=OFF -DGRAINPACK_BUILD_PYTHON=OFF"
# The flags go in through the environment, which a first configure reads (CFLAGS, CXXFLAGS, LDFLAGS).
configure() {
  dir=$1 san=$2
  shift 2
  rm -rf "$dir"
  # shellcheck disable=SC2086
  CFLAGS="$san" CXXFLAGS="$san" LDFLAGS="$san" cmake -S . -B "$dir" $common "$@" > /dev/null
}
if [ "$which" = tsan ] || [ "$which" = all ]; then
  configure build-tsan "-fsanitize=thread" -DGRAINPACK_CPU_DISPATCH=OFF -DGRAINPACK_BUILD_PRECOMPUTE=OFF
  cmake --build build-tsan -j2 --target unit_tests
  TSAN_OPTIONS="halt_on_error=1" build-tsan/tests/unit_tests --gtest_brief=1
fi
if [ "$which" = asan ] || [ "$which" = all ]; then
  configure build-asan "-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
  cmake --build build-asan -j2 --target unit_tests physics_tests demo_tests dem_tests
  export ASAN_OPTIONS="detect_leaks=1" UBSAN_OPTIONS="print_stacktrace=1"
  for t in unit_tests physics_tests demo_tests; do build-asan/tests/$t --gtest_brief=1; done
  OMP_NUM_THREADS=2 build-asan/tests/dem_tests --gtest_brief=1
fi
echo "sanitizers: $which passed"
