#!/bin/sh
# Builds the three libFuzzer targets with clang (ASan + UBSan + libFuzzer) and runs each on its
# committed seed corpus (docs/reliability.md):
#   fuzz/run.sh [SECONDS_PER_TARGET | -runs=N]     default 20 s each; a new crash is an error
# Targets: the table reader, the DEM case reader, the demo case reader.
set -eu
cd "$(dirname "$0")/.."
budget=${1:-20}
out=build-fuzz
mkdir -p "$out"
cxx="clang++ -std=c++20 -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined"
inc="-Isrc -Iinclude -Ibuild/include -I$out/include -Icommon -Iprecompute/dem -Idemo_solver $(pkg-config --cflags eigen3 2>/dev/null || echo -I/usr/include/eigen3)"
mkdir -p "$out/include/grainpack"
# The generated headers a build tree would hold.
[ -f "$out/include/grainpack/export.h" ] || printf '#define GP_EXPORT\n#define GP_NO_EXPORT\n' > "$out/include/grainpack/export.h"
[ -f "$out/include/grainpack/version.h" ] || printf '#define GP_VERSION_MAJOR 0\n#define GP_VERSION_MINOR 1\n#define GP_VERSION_PATCH 0\n#define GP_VERSION_STRING "0.1.0"\n' > "$out/include/grainpack/version.h"
core="src/table.cpp src/interp.cpp src/geometry.cpp src/hydro.cpp"
# shellcheck disable=SC2086
$cxx $inc fuzz/fuzz_table.cpp $core -o "$out/fuzz_table"
# shellcheck disable=SC2086
$cxx $inc fuzz/fuzz_dem_case.cpp precompute/dem/case_file.cpp precompute/dem/liquid.cpp precompute/dem/drag.cpp $core -o "$out/fuzz_dem_case"
# (the demo reads cases through its own code; the library it links is the built one)
# shellcheck disable=SC2086
$cxx $inc fuzz/fuzz_demo_case.cpp demo_solver/mushy1d.cpp demo_solver/kynch.cpp -L"${GRAINPACK_LIB_DIR:-build/src}" -lgrainpack \
  -Wl,-rpath,"$PWD/${GRAINPACK_LIB_DIR:-build/src}" -lsundials_arkode -lsundials_nvecserial -o "$out/fuzz_demo_case"
case $budget in -runs=*) limit=$budget ;; *) limit="-max_total_time=$budget" ;; esac
for t in table dem_case demo_case; do
  mkdir -p "$out/corpus_$t"
  "$out/fuzz_$t" "$limit" -max_len=4096 -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 "$out/corpus_$t" "fuzz/corpus/$t" 2>&1 | \
    grep -E "stat::number_of_executed_units|Done|ERROR|SUMMARY" || true
  ls "$out"/crash-* "$out"/leak-* "$out"/timeout-* 2> /dev/null && { echo "fuzz_$t: failure found"; exit 1; }
done
echo "fuzz: no crash, leak or hang"
