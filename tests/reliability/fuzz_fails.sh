#!/bin/sh
# The fuzz stage of .ci/run can fail: fuzz/run.sh, with the faults of fuzz/planted_faults.hpp
# built in, must exit non-zero and keep the input under its output folder for a planted crash,
# leak and hang in each target, and must fail on a target that cannot start.
#   tests/reliability/fuzz_fails.sh BUILD_DIR WORK_DIR
set -u
src=$(cd "$(dirname "$0")/../.." && pwd)
build=$(cd "$1" && pwd)
work=$2
rm -rf "$work" && mkdir -p "$work"
work=$(cd "$work" && pwd)
fail=0
# The demo target links a copy of the library that the last case removes.
mkdir -p "$work/lib" && cp -P "$build"/src/libgrainpack.so* "$work/lib/"
export GP_FUZZ_OUT="$work/out" GP_FUZZ_PLANT=1 GP_FUZZ_TIMEOUT=2 GRAINPACK_LIB_DIR="$work/lib"
GP_FUZZ_SKIP_BUILD=0 "$src/fuzz/run.sh" -runs=1 > "$work/build.log" 2>&1 || { cat "$work/build.log"; echo "FAIL: the planted targets do not build or pass clean inputs"; exit 1; }
for t in table dem_case demo_case; do
  for fault in CRASH:crash LEAK:leak HANG:timeout; do
    word=${fault%%:*} kind=${fault#*:}
    rm -rf "$GP_FUZZ_OUT/corpus_$t" "$GP_FUZZ_OUT"/crash-* "$GP_FUZZ_OUT"/leak-* "$GP_FUZZ_OUT"/timeout-*
    mkdir -p "$GP_FUZZ_OUT/corpus_$t" && printf '%s planted\n' "$word" > "$GP_FUZZ_OUT/corpus_$t/planted"
    GP_FUZZ_TARGETS=$t GP_FUZZ_SKIP_BUILD=1 "$src/fuzz/run.sh" -runs=20 > "$work/$t.$kind.log" 2>&1
    status=$?
    kept=$(ls "$GP_FUZZ_OUT" | grep -c "^$kind-")
    if [ "$status" -ne 0 ] && [ "$kept" -ge 1 ] && grep -q "fuzz_$t: FAILED" "$work/$t.$kind.log"; then
      echo "ok: $t, planted $kind: exit $status, input kept as $(ls "$GP_FUZZ_OUT" | grep "^$kind-" | head -n 1)"
    else
      echo "FAIL: $t, planted $kind: exit $status, $kept $kind-* file(s) under $GP_FUZZ_OUT"; tail -n 20 "$work/$t.$kind.log"; fail=1
    fi
  done
done
rm -rf "$GP_FUZZ_OUT/corpus_demo_case"
rm -f "$work"/lib/libgrainpack.so*
GP_FUZZ_TARGETS=demo_case GP_FUZZ_SKIP_BUILD=1 "$src/fuzz/run.sh" -runs=20 > "$work/nostart.log" 2>&1
status=$?
if [ "$status" -ne 0 ] && grep -q "fuzz_demo_case: FAILED: the target cannot start" "$work/nostart.log"; then
  echo "ok: a target that cannot start fails the run (exit $status)"
else
  echo "FAIL: a target that cannot start: exit $status"; cat "$work/nostart.log"; fail=1
fi
exit $fail
