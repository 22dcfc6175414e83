#!/usr/bin/env bash
# Issue 8's verification run (see VERIFICATION.md):
#   1. every cargo-fuzz target for a bounded number of executions
#      (GRASPSPAN_FUZZ_RUNS, default 10^6 each), seeded from fuzz/corpus/;
#   2. Miri on the C-layer tests (tests/capi.rs, tests/capi_miri.rs);
#   3. the bounded near-degenerate differential slice and the orderings /
#      rigid-motion test (cargo test --release).
# Ends with a line "N passed, M failed"; exits non-zero if anything failed.
#
# Needs: nightly toolchain with miri and rust-src, cargo-fuzz
#   rustup component add miri rust-src --toolchain nightly
#   cargo install cargo-fuzz --locked
# Options (environment): GRASPSPAN_FUZZ_RUNS=<n> executions per target;
#   GRASPSPAN_FUZZ_TARGETS="a b" a subset; GRASPSPAN_SKIP_MIRI=1;
#   GRASPSPAN_SKIP_FUZZ=1; GRASPSPAN_CAMPAIGN=1 for the 10^6 campaign.
set -uo pipefail
cd "$(dirname "$0")/.."
export CARGO_TERM_COLOR=never

RUNS=${GRASPSPAN_FUZZ_RUNS:-1000000}
TARGETS=${GRASPSPAN_FUZZ_TARGETS:-"filter filter_report filter_batch forces_span torques_span force_closure force_closure_gjk verifiers"}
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

# One fuzz target: new inputs go to a scratch corpus, the committed seeds
# are read only; -runs bounds the work, -timeout flags a hang (any input
# taking over 10 s), a crash or failed assertion leaves its input in
# fuzz/artifacts/<target>/.
fuzz_one() {
  local target=$1
  local scratch
  scratch=$(mktemp -d)
  local log=$scratch/log
  (cd fuzz && cargo +nightly fuzz run "$target" "$scratch" "corpus/$target" -- \
    -runs="$RUNS" -max_len=600 -timeout=10 -rss_limit_mb=2048 -print_final_stats=1) \
    >"$log" 2>&1
  local rc=$?
  grep -E "^Done [0-9]+ runs|stat::number_of_executed_units|stat::peak_rss_mb" "$log" | sed "s/^/  [$target] /"
  if [ $rc -ne 0 ]; then
    tail -40 "$log"
  fi
  rm -rf "$scratch"
  return $rc
}

if [ "${GRASPSPAN_SKIP_FUZZ:-0}" != 1 ]; then
  check "fuzz build" bash -c 'cd fuzz && cargo +nightly fuzz build'
  for t in $TARGETS; do
    check "fuzz $t ($RUNS runs)" fuzz_one "$t"
  done
fi

if [ "${GRASPSPAN_SKIP_MIRI:-0}" != 1 ]; then
  # libm's x86 sqrt is inline assembly, which Miri cannot run: the C layer
  # is checked with the pure-Rust micromath backend (same capi code).
  MIRI_FEATURES="--no-default-features --features capi,micromath"
  check "miri: tests/capi.rs" cargo +nightly miri test $MIRI_FEATURES --test capi
  check "miri: tests/capi_miri.rs" cargo +nightly miri test $MIRI_FEATURES --test capi_miri
fi

check "differential slice" cargo test --release --test differential -- --nocapture
check "orderings and rigid motions" cargo test --release --test orderings -- --nocapture
check "C layer (native)" cargo test --release --features capi --test capi_miri

if [ ${#failures[@]} -gt 0 ]; then
  printf 'failed: %s\n' "${failures[@]}"
fi
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
