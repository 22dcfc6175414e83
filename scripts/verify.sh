#!/usr/bin/env bash
# The whole verification run (see VERIFICATION.md):
#   1-2. scripts/ci-verify.sh: every cargo-fuzz target for at least
#        GRASPSPAN_FUZZ_RUNS executions (default 10^6 each) and Miri on the
#        C-layer tests (it installs the pinned nightly and cargo-fuzz);
#   3-4. the bounded near-degenerate differential slice (or, with
#        GRASPSPAN_CAMPAIGN=1, the 10^6-per-test campaign) and the
#        orderings / rigid-motion test (cargo test --release);
#   and the C-layer Miri tests natively.
# Ends with a line "N passed, M failed"; exits non-zero if anything failed.
# Options: those of scripts/ci-verify.sh (GRASPSPAN_FUZZ_RUNS,
#   GRASPSPAN_FUZZ_TARGETS, GRASPSPAN_FUZZ_PARALLEL, GRASPSPAN_SKIP_FUZZ,
#   GRASPSPAN_SKIP_MIRI, ...), and GRASPSPAN_CAMPAIGN=1.
set -uo pipefail
cd "$(dirname "$0")/.."
export CARGO_TERM_COLOR=never

passed=0
failed=0
failures=()

check() {
  local name=$1
  shift
  local start=$SECONDS
  echo "=== $name"
  if "$@"; then
    passed=$((passed + 1))
    echo "--- PASS $name ($((SECONDS - start)) s)"
  else
    failed=$((failed + 1))
    failures+=("$name")
    echo "--- FAIL $name ($((SECONDS - start)) s)"
  fi
}

# Fuzz and Miri: ci-verify.sh's own tally is added to this one.
log=$(mktemp)
bash scripts/ci-verify.sh 2>&1 | tee "$log"
tally=$(grep -E '^[0-9]+ passed, [0-9]+ failed$' "$log" | tail -1)
rm -f "$log"
if [ -n "$tally" ]; then
  read -r p _ f _ <<<"$tally"
  passed=$((passed + p))
  failed=$((failed + f))
  [ "$f" -gt 0 ] && failures+=("$f step(s) of scripts/ci-verify.sh")
else
  failed=$((failed + 1))
  failures+=("scripts/ci-verify.sh (no tally)")
fi

check "differential slice" cargo test --release --test differential -- --nocapture
check "orderings and rigid motions" cargo test --release --test orderings -- --nocapture
check "C layer (native)" cargo test --release --features capi --test capi_miri

if [ ${#failures[@]} -gt 0 ]; then
  printf 'failed: %s\n' "${failures[@]}"
fi
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
