#!/bin/sh
# Builds the three libFuzzer targets with clang (ASan + UBSan + libFuzzer) and runs each on its
# committed seed corpus (docs/reliability.md):
#   fuzz/run.sh [SECONDS_PER_TARGET | -runs=N]     default 20 s each
# Targets: the table reader, the DEM case reader, the demo case reader. The run fails (exit 1,
# naming the target) when a target finds a crash, leak or hang, when it exits non-zero for any
# other reason, or when it cannot start (a library not found, say); the input that failed is kept
# under the output folder ($GP_FUZZ_OUT, default build-fuzz/) as crash-*, leak-* or timeout-*.
# GP_FUZZ_PLANT=1 builds the targets with the faults planted for tests/reliability/fuzz_fails.sh
# (an input starting CRASH traps, LEAK leaks, HANG spins): never for a real campaign.
set -eu
cd "$(dirname "$0")/.."
budget=${1:-20}
out=${GP_FUZZ_OUT:-build-fuzz}
timeout_s=${GP_FUZZ_TIMEOUT:-10}
targets=${GP_FUZZ_TARGETS:-table dem_case demo_case}
mkdir -p "$out"
plant=""
[ "${GP_FUZZ_PLANT:-0}" = 1 ] && plant="-DGP_FUZZ_PLANTED_FAULTS=1"
cxx="clang++ -std=c++20 -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined $plant"
inc="-Isrc -Iinclude -Ibuild/include -I$out/include -Icommon -Iprecompute/dem -Idemo_solver $(pkg-config --cflags eigen3 2>/dev/null || echo -I/usr/include/eigen3)"
mkdir -p "$out/include/grainpack"
# The generated headers a build tree would hold.
[ -f "$out/include/grainpack/export.h" ] || printf '#define GP_EXPORT\n#define GP_NO_EXPORT\n' > "$out/include/grainpack/export.h"
[ -f "$out/include/grainpack/version.h" ] || printf '#define GP_VERSION_MAJOR 0\n#define GP_VERSION_MINOR 1\n#define GP_VERSION_PATCH 0\n#define GP_VERSION_STRING "0.1.0"\n' > "$out/include/grainpack/version.h"
core="src/table.cpp src/interp.cpp src/geometry.cpp src/hydro.cpp"
# The demo target links the built library: an absolute folder is taken as it is, a relative one
# from the repository root, so the run path is right either way.
libdir=${GRAINPACK_LIB_DIR:-build/src}
case $libdir in /*) ;; *) libdir="$PWD/$libdir" ;; esac
for t in $targets; do
  # GP_FUZZ_SKIP_BUILD=1 reuses targets already built in $out (the fault tests run them often).
  [ "${GP_FUZZ_SKIP_BUILD:-0}" = 1 ] && [ -x "$out/fuzz_$t" ] && continue
  case $t in
    # shellcheck disable=SC2086
    table) $cxx $inc fuzz/fuzz_table.cpp $core -o "$out/fuzz_table" ;;
    # shellcheck disable=SC2086
    dem_case) $cxx $inc fuzz/fuzz_dem_case.cpp precompute/dem/case_file.cpp precompute/dem/resolve.cpp precompute/dem/liquid.cpp precompute/dem/drag.cpp $core \
                -o "$out/fuzz_dem_case" ;;
    # (the demo reads cases through its own code; the library it links is the built one)
    # shellcheck disable=SC2086
    demo_case) $cxx $inc fuzz/fuzz_demo_case.cpp demo_solver/mushy1d.cpp demo_solver/kynch.cpp demo_solver/startup.cpp -L"$libdir" -lgrainpack \
                 -Wl,-rpath,"$libdir" -lsundials_arkode -lsundials_nvecserial -o "$out/fuzz_demo_case" ;;
    *) echo "fuzz: unknown target $t" >&2; exit 2 ;;
  esac
done
case $budget in -runs=*) limit=$budget ;; *) limit="-max_total_time=$budget" ;; esac
# A target that cannot start (its shared library missing, say) prints nothing of libFuzzer's.
for t in $targets; do
  if ! "$out/fuzz_$t" -runs=0 -artifact_prefix="$out/" > "$out/fuzz_$t.start.log" 2>&1; then
    cat "$out/fuzz_$t.start.log" >&2
    echo "fuzz_$t: FAILED: the target cannot start" >&2
    exit 1
  fi
done
for t in $targets; do
  mkdir -p "$out/corpus_$t"
  before=$(ls "$out" | grep -cE '^(crash|leak|timeout|oom|slow-unit)-' || true)
  status=0
  # The artifacts (the input that failed) go under $out, not into the working folder.
  "$out/fuzz_$t" "$limit" -max_len=4096 -timeout="$timeout_s" -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$out/" "$out/corpus_$t" "fuzz/corpus/$t" > "$out/fuzz_$t.log" 2>&1 || status=$?
  grep -E "stat::number_of_executed_units|Done [0-9]+ runs|ERROR|SUMMARY" "$out/fuzz_$t.log" || true
  after=$(ls "$out" | grep -cE '^(crash|leak|timeout|oom|slow-unit)-' || true)
  if [ "$status" -ne 0 ] || [ "$after" -gt "$before" ]; then
    tail -n 40 "$out/fuzz_$t.log" >&2
    echo "fuzz_$t: FAILED (exit status $status); input kept:" >&2
    ls -t "$out" | grep -E '^(crash|leak|timeout|oom)-' | head -n 3 | sed "s|^|  $out/|" >&2
    exit 1
  fi
done
echo "fuzz: no crash, leak or hang"
