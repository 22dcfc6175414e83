#!/usr/bin/env bash
# Instruction-count guards, under valgrind's callgrind (counts are stable
# where this machine's times drift by 10-50 %). Each guard fails when a
# count rises well above what the current code executes:
#
#   memset   `memset` inside a run of examples/quality_dump, which calls
#            `quality` (a fresh workspace per call) on 20 mesh grasps:
#            5,220 today; a workspace written whole on creation (0.8 MB, what
#            rustc does for an all-zero constant) costs ~28 million a call.
#   quality  `quality_in` on the 96 grasps of `quality_dump --mesh 12 --seed 3`
#            (48 force closure) at the default tolerance 1e-3: 27.9 million
#            today; the guard is 35 million.
#   filter   the filter on 5,000 grasps that pass all five tests
#            (examples/filter_classes pass 5000 spot): 14.9 million today
#            (2,981 a grasp, the AVX2 build where the processor has AVX2);
#            the guard is 18 million (3,600 a grasp).
#
#   scripts/instruction-counts.sh     all three (builds the examples first)
set -euo pipefail
cd "$(dirname "$0")/.."
export CARGO_TARGET_DIR=${CARGO_TARGET_DIR:-target}
cargo build --release --example quality_dump --example filter_classes
bin="$CARGO_TARGET_DIR/release/examples"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failed=0

# count OUT -- COMMAND...: callgrind's total for the collected part.
count() {
  local out=$1
  shift 2
  valgrind --tool=callgrind --callgrind-out-file="$out" "$@" >"$out.log" 2>&1 ||
    { cat "$out.log" >&2; echo "FAIL: valgrind $*" >&2; return 1; }
  local total
  total=$(sed -n 's/.*Collected : \([0-9]*\).*/\1/p' "$out.log")
  [ -n "$total" ] || { cat "$out.log" >&2; echo "FAIL: no count from valgrind $*" >&2; return 1; }
  echo "$total"
}

# check NAME VALUE LIMIT [FLOOR]: VALUE <= LIMIT, and >= FLOOR (a count of
# almost nothing means the collected function was not found, renamed or
# inlined away, and the guard would hold for any code).
check() {
  if [ "$2" -lt "${4:-0}" ]; then
    printf 'FAIL %-8s %12d instructions: below %d, the collected function was not found\n' "$1" "$2" "$4"
    failed=1
  elif [ "$2" -le "$3" ]; then
    printf 'ok   %-8s %12d instructions (guard %d)\n' "$1" "$2" "$3"
  else
    printf 'FAIL %-8s %12d instructions (guard %d)\n' "$1" "$2" "$3"
    failed=1
  fi
}

memset=$(count "$work/memset" -- --toggle-collect='*memset*' \
  "$bin/quality_dump" --mesh 5 --seed 9 --out /dev/null)
check memset "${memset:-0}" 1000000

quality=$(count "$work/quality" -- --toggle-collect='graspspan::quality::quality_in' \
  "$bin/quality_dump" --mesh 12 --seed 3 --out /dev/null)
check quality "${quality:-0}" 35000000 1000000

filter=$(count "$work/filter" -- --toggle-collect='filter_classes::run*' \
  "$bin/filter_classes" pass 5000 spot)
check filter "${filter:-0}" 18000000 1000000

exit "$failed"
