#!/usr/bin/env bash
# CI's adversarial verification run (VERIFICATION.md sections 1-2),
# self-contained for a fresh machine with rustup and stable Rust:
#   1. installs a pinned nightly (minimal profile + miri + rust-src) and a
#      pinned cargo-fuzz if missing;
#   2. builds all cargo-fuzz targets once (one cargo invocation, ASan,
#      release + debug assertions) and runs every target for at least
#      GRASPSPAN_FUZZ_RUNS executions (default 10^6), GRASPSPAN_FUZZ_PARALLEL
#      targets at a time (default: the number of cores), seeded from
#      fuzz/corpus/<target> and fuzz/regressions/<target>;
#   3. Miri on the C-layer tests tests/capi.rs and tests/capi_miri.rs
#      (pure-Rust micromath backend: libm's x86 sqrt is inline assembly,
#      which Miri cannot run).
# Prints wall and CPU seconds per step, ends with "N passed, M failed" and
# exits non-zero if any step failed.
#
# If the nightly cannot be installed, the fuzz targets are built with the
# stable toolchain and RUSTC_BOOTSTRAP=1 (stable ships the ASan runtime);
# Miri exists only on nightly, so its steps then count as failed.
#
# Environment: GRASPSPAN_NIGHTLY (toolchain, default below),
#   GRASPSPAN_FUZZ_RUNS, GRASPSPAN_FUZZ_SEED (libFuzzer -seed, default 1;
#   0 = random), GRASPSPAN_FUZZ_TARGETS="a b" (a subset),
#   GRASPSPAN_FUZZ_PARALLEL, GRASPSPAN_FUZZ_TIME_LIMIT (seconds per target,
#   default 2400: a target that has not finished its runs by then fails;
#   force_closure_gjk, the slowest, took 1,278 s on 2026-12-22),
#   GRASPSPAN_SKIP_FUZZ=1, GRASPSPAN_SKIP_MIRI=1, CARGO_TARGET_DIR.
set -uo pipefail
cd "$(dirname "$0")/.."
ROOT=$PWD
export CARGO_TERM_COLOR=never

NIGHTLY=${GRASPSPAN_NIGHTLY:-nightly-2026-05-20}
CARGO_FUZZ_VERSION=0.13.2
RUNS=${GRASPSPAN_FUZZ_RUNS:-1000000}
# A fixed libFuzzer seed makes CI's run repeatable (the same inputs on the
# same build); GRASPSPAN_FUZZ_SEED=0 asks libFuzzer for a random one, as a
# longer campaign should.
SEED=${GRASPSPAN_FUZZ_SEED:-1}
# Longest first (force_closure_gjk alone is ~half of the CPU time), so the
# last targets to finish are short ones.
TARGETS=${GRASPSPAN_FUZZ_TARGETS:-"force_closure_gjk filter_report filter filter_batch force_closure torques_span verifiers forces_span"}
PARALLEL=${GRASPSPAN_FUZZ_PARALLEL:-$(nproc 2>/dev/null || echo 2)}
TIME_LIMIT=${GRASPSPAN_FUZZ_TIME_LIMIT:-2400}

# shellcheck source=scripts/tally.sh
source "$ROOT/scripts/tally.sh"
TIMEFORMAT='%R %U %S'
# fds 3 and 4: the steps' own output, while `time`'s goes to a variable.
exec 3>&1 4>&2

# Runs one step, timing it (wall, and CPU of all its child processes).
check() {
  local name=$1
  shift
  echo "=== $name"
  local times rc
  times=$({ time "$@" 1>&3 2>&4; } 2>&1)
  rc=$?
  record "$name" "$rc" "$times"
}

# Tallies a finished step: "PASS|FAIL name (wall s, cpu s)".
record() {
  local name=$1 rc=$2
  local wall user sys
  read -r wall user sys <<<"$3"
  local cpu
  cpu=$(awk -v u="$user" -v s="$sys" 'BEGIN { printf "%.1f", u + s }')
  tally "$name" "$rc" "wall ${wall} s, cpu ${cpu} s"
}

install_nightly() {
  rustup toolchain install "$NIGHTLY" --profile minimal \
    --component miri --component rust-src &&
    rustc "+$NIGHTLY" -V && cargo "+$NIGHTLY" miri --version
}

install_cargo_fuzz() {
  if cargo fuzz --version >/dev/null 2>&1; then
    cargo fuzz --version
  else
    cargo install cargo-fuzz --version "$CARGO_FUZZ_VERSION" --locked
  fi
}

# The toolchain for cargo-fuzz: the nightly, or stable with RUSTC_BOOTSTRAP.
fuzz_cargo() {
  # Build output: fuzz/target/, or CARGO_TARGET_DIR/<triple>/ (cargo-fuzz
  # passes --target, so it never mixes with the main crate's builds).
  if [ "$nightly_ok" = 1 ]; then
    (cd "$ROOT/fuzz" && cargo "+$NIGHTLY" fuzz "$@")
  else
    (cd "$ROOT/fuzz" && RUSTC_BOOTSTRAP=1 cargo +stable fuzz "$@")
  fi
}

# One fuzz target, in the background of the pool below. New inputs go to a
# scratch corpus (the committed seeds are read only); -runs bounds the work,
# -timeout=10 makes any input taking over 10 s a failure (a hang), a crash
# or failed assertion leaves its input in fuzz/artifacts/<target>/. Passes
# only if libFuzzer exits 0 after at least RUNS executions.
fuzz_one() {
  local target=$1 out=$2
  local scratch seeds=("corpus/$target")
  scratch=$(mktemp -d)
  [ -d "$ROOT/fuzz/regressions/$target" ] && seeds+=("regressions/$target")
  local rc times
  times=$({ time timeout "$TIME_LIMIT" bash -c 'cd "$0" && "$@"' "$ROOT" \
    fuzz_cargo_run "$target" "$scratch" "${seeds[@]}" >"$out.log" 2>&1; } 2>&1)
  rc=$?
  local executed
  executed=$(sed -n 's/^stat::number_of_executed_units: *//p' "$out.log" | tail -1)
  if [ $rc -eq 0 ] && [ "${executed:-0}" -lt "$RUNS" ]; then
    echo "only ${executed:-0} executions, fewer than $RUNS" >>"$out.log"
    rc=1
  fi
  [ $rc -eq 124 ] && echo "time limit of $TIME_LIMIT s reached" >>"$out.log"
  echo "$rc $times ${executed:-0}" >"$out.result"
  rm -rf "$scratch"
}

# `cargo fuzz run` for the pool (a function so `timeout` can run it).
fuzz_cargo_run() {
  local target=$1 scratch=$2
  shift 2
  fuzz_cargo run "$target" "$scratch" "$@" -- \
    -runs="$RUNS" -seed="$SEED" -max_len=600 -timeout=10 -rss_limit_mb=2048 -print_final_stats=1
}
export -f fuzz_cargo fuzz_cargo_run
export NIGHTLY ROOT RUNS SEED

# Runs the targets PARALLEL at a time and tallies each one.
fuzz_all() {
  local logs
  logs=$(mktemp -d)
  local running=0 t
  for t in $TARGETS; do
    echo "    start fuzz $t"
    fuzz_one "$t" "$logs/$t" &
    running=$((running + 1))
    if [ "$running" -ge "$PARALLEL" ]; then
      wait -n
      running=$((running - 1))
    fi
  done
  wait
  for t in $TARGETS; do
    local rc wall user sys executed
    read -r rc wall user sys executed <"$logs/$t.result"
    grep -E "^Done [0-9]+ runs|stat::(number_of_executed_units|average_exec_per_sec|peak_rss_mb)" \
      "$logs/$t.log" | sed "s/^/  [$t] /"
    if [ "$rc" -ne 0 ]; then
      tail -60 "$logs/$t.log"
    fi
    record "fuzz $t ($executed executions)" "$rc" "$wall $user $sys"
  done
  rm -rf "$logs"
}

echo "=== setup: nightly $NIGHTLY, cargo-fuzz $CARGO_FUZZ_VERSION"
check "install $NIGHTLY (miri, rust-src)" install_nightly
nightly_ok=0
if rustc "+$NIGHTLY" -V >/dev/null 2>&1 && cargo "+$NIGHTLY" miri --version >/dev/null 2>&1; then
  nightly_ok=1
else
  echo "    nightly unavailable: fuzzing with stable + RUSTC_BOOTSTRAP=1, Miri cannot run"
fi
export nightly_ok
check "install cargo-fuzz" install_cargo_fuzz

if [ "${GRASPSPAN_SKIP_FUZZ:-0}" != 1 ]; then
  check "fuzz build (all targets)" fuzz_cargo build
  fuzz_all
fi

if [ "${GRASPSPAN_SKIP_MIRI:-0}" != 1 ]; then
  MIRI_FEATURES=(--no-default-features --features capi,micromath)
  if [ "$nightly_ok" = 1 ]; then
    check "miri setup (sysroot)" cargo "+$NIGHTLY" miri setup
    check "miri: tests/capi.rs" cargo "+$NIGHTLY" miri test "${MIRI_FEATURES[@]}" --test capi
    check "miri: tests/capi_miri.rs" cargo "+$NIGHTLY" miri test "${MIRI_FEATURES[@]}" --test capi_miri
  else
    record "miri (needs the nightly toolchain)" 1 "0 0 0"
  fi
fi

tally_summary
