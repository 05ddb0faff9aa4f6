#!/bin/sh
# The sanitizer stage of .ci/run can fail: scripts/sanitizers.sh with each planted fault of
# tests/reliability/planted_fault_test.cpp must exit non-zero naming the planted test.
#   tests/reliability/sanitizers_fail.sh WORK_DIR
set -u
src=$(cd "$(dirname "$0")/../.." && pwd)
work=$1
rm -rf "$work" && mkdir -p "$work"
fail=0
for entry in race:tsan heap_overflow:asan use_after_free:asan signed_overflow:asan leak:asan; do
  kind=${entry%%:*} stage=${entry#*:}
  GP_SANITIZER_PLANT=$kind "$src/scripts/sanitizers.sh" "$stage" > "$work/$kind.log" 2>&1
  status=$?
  report=$(grep -m1 -oE '(ERROR|WARNING): [A-Za-z]+Sanitizer: [a-z -]+|runtime error: [a-z ]+' "$work/$kind.log")
  if [ "$status" -ne 0 ] && [ -n "$report" ] && grep -q "planted_fault_test FAILED" "$work/$kind.log"; then
    echo "ok: planted $kind fails the $stage stage (exit $status): $report"
  else
    echo "FAIL: planted $kind under $stage: exit $status"; tail -n 30 "$work/$kind.log"; fail=1
  fi
done
exit $fail
