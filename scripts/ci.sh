#!/usr/bin/env bash
# The project's checks behind one entry, each suite run once:
#
#   scripts/ci.sh provision      what a fresh machine lacks (below), nothing else
#   scripts/ci.sh all            every check, in two lanes side by side (all but header, which ffi runs)
#   scripts/ci.sh STEP [STEP…]   single checks:
#     lint      cargo fmt, clippy on every feature set (warnings denied)
#     msrv      build on the declared rust-version (Cargo.toml)
#     no-std    the no_std library builds (three MCU targets, libm and micromath)
#     test      the README's test command: cargo test --release --features capi,std
#     quality   the quality measure against qhull, bounded slice (scripts/quality-oracle.sh)
#     python    the Python package: build, install, pytest, example (python/ci.sh)
#     header    include/graspspan.h in sync with cbindgen (also part of ffi)
#     docs      cargo doc on every feature, warnings denied
#     package   cargo package (what cargo publish would upload, built on its own)
#     ffi       C and C++ consumers, Bullet and FCL harnesses (ffi-tests/run.sh)
#     qemu      the firmware under QEMU (examples/firmware/qemu-test)
#     counts    instruction-count guards under callgrind (scripts/instruction-counts.sh)
#     fuzz      every fuzz target, GRASPSPAN_FUZZ_RUNS executions each (scripts/ci-verify.sh)
#     miri      Miri on the C layer's tests, no_std (scripts/ci-verify.sh)
#   and, outside `all`, the bounded campaigns with their figures printed:
#     differential  the near-degenerate differential slice (GRASPSPAN_CAMPAIGN=1: 10^6 per test)
#     orderings     all 24 contact orderings and rigid motions
#
# Provisioning (rustup components and targets, the MSRV toolchain, the
# pinned nightly with Miri, cbindgen, cargo-fuzz, the distribution's
# packages one `apt-get install` each, and one Python virtual environment
# for the quality oracle and the Python package at $GRASPSPAN_VENV) is
# separate from the checks, which install nothing.
#
# Each step prints its wall time; a run ends with "N passed, M failed" and
# exits non-zero when any step failed (every step runs regardless).
set -uo pipefail
cd "$(dirname "$0")/.."
export CARGO_TERM_COLOR=never
export CARGO_TARGET_DIR=${CARGO_TARGET_DIR:-$PWD/target}
export GRASPSPAN_VENV=${GRASPSPAN_VENV:-$CARGO_TARGET_DIR/ci-venv}
# The quality oracle's scipy comes from the same environment.
export QUALITY_VENV=$GRASPSPAN_VENV

NIGHTLY=${GRASPSPAN_NIGHTLY:-nightly-2026-05-20}
CBINDGEN_VERSION=0.29.4
CARGO_FUZZ_VERSION=0.13.2
APT_PACKAGES="cmake gcc-arm-none-eabi libnewlib-arm-none-eabi qemu-system-arm qemu-system-misc
  libbullet-dev libfcl-dev libqhull-dev libeigen3-dev pkg-config python3-venv valgrind"
PIP_PACKAGES="numpy scipy maturin pytest hypothesis trimesh matplotlib tqdm"
MCU_TARGETS="thumbv6m-none-eabi thumbv7em-none-eabihf riscv32imac-unknown-none-elf"
LANE1="lint msrv no-std test docs package ffi qemu counts"
LANE2="quality python fuzz miri"
ALL="$LANE1 $LANE2"

msrv() { sed -n 's/^rust-version = "\(.*\)"/\1/p' Cargo.toml; }

provision() {
  rustup component add clippy rustfmt &&
    rustup target add $MCU_TARGETS &&
    rustup toolchain install "$(msrv)" --profile minimal &&
    # Without the nightly the fuzz step falls back to stable and the miri
    # step fails on its own; provisioning goes on.
    { rustup toolchain install "$NIGHTLY" --profile minimal --component miri --component rust-src ||
      echo "scripts/ci.sh: $NIGHTLY unavailable" >&2; } &&
    { command -v cbindgen >/dev/null 2>&1 ||
      cargo install cbindgen --version "$CBINDGEN_VERSION" --locked; } &&
    { cargo fuzz --version >/dev/null 2>&1 ||
      cargo install cargo-fuzz --version "$CARGO_FUZZ_VERSION" --locked; } &&
    apt-get update &&
    for pkg in $APT_PACKAGES; do
      DEBIAN_FRONTEND=noninteractive apt-get install -y "$pkg" || return 1
    done &&
    { [ -x "$GRASPSPAN_VENV/bin/python" ] || python3 -m venv "$GRASPSPAN_VENV"; } &&
    "$GRASPSPAN_VENV/bin/python" -m pip install --quiet --upgrade pip &&
    for pkg in $PIP_PACKAGES; do
      "$GRASPSPAN_VENV/bin/python" -m pip install --quiet "$pkg" || return 1
    done
}

step_lint() {
  cargo fmt --check &&
    cargo clippy --all-targets -- -D warnings &&
    cargo clippy --all-targets --features capi -- -D warnings &&
    cargo clippy --all-targets --features capi,std -- -D warnings &&
    cargo clippy --lib --features capi,panic-handler -- -D warnings &&
    cargo clippy --lib --features std -- -D warnings
}

step_msrv() {
  cargo "+$(msrv)" build --release --features capi,std &&
    cargo "+$(msrv)" build --release --no-default-features --features micromath
}

step_no_std() {
  cargo build --release || return 1
  for target in $MCU_TARGETS; do
    cargo build --release --target "$target" &&
      cargo build --release --target "$target" --no-default-features --features micromath ||
      return 1
  done
  # The C layer's quality entry points without std, natively (Miri runs
  # the other C-layer suites without std; this one is too slow under it).
  cargo test --release --features capi --test capi_quality
}

# The README's test command: every Rust suite, the C layer's and the doc
# tests, parallel batches included.
step_test() { cargo test --release --features capi,std; }
step_quality() { bash scripts/quality-oracle.sh; }
step_python() { bash python/ci.sh; }
step_header() { cbindgen --config cbindgen.toml --crate graspspan --output include/graspspan.h --verify; }
step_docs() { RUSTDOCFLAGS="-D warnings" cargo doc --no-deps --all-features; }
step_package() { cargo package --locked; }
# Its Rust tests of the C entry points run in the test step.
step_ffi() { GRASPSPAN_FFI_SKIP_RUST_TESTS=1 bash ffi-tests/run.sh; }
step_qemu() { bash examples/firmware/qemu-test; }
step_counts() { bash scripts/instruction-counts.sh; }
step_fuzz() { GRASPSPAN_SKIP_MIRI=1 bash scripts/ci-verify.sh; }
step_miri() { GRASPSPAN_SKIP_FUZZ=1 bash scripts/ci-verify.sh; }
step_differential() { cargo test --release --features capi,std --test differential -- --nocapture; }
step_orderings() { cargo test --release --features capi,std --test orderings -- --nocapture; }

# shellcheck source=scripts/tally.sh
source scripts/tally.sh

run() {
  local name=$1 start=$SECONDS
  local fn=step_${name//-/_}
  if ! declare -F "$fn" >/dev/null; then
    echo "scripts/ci.sh: no step '$name' (steps: provision all $ALL differential orderings)" >&2
    exit 2
  fi
  printf '\n=== %s (at %s s)\n' "$name" "$SECONDS"
  "$fn"
  rc_of_last=$?
  detail_of_last="$((SECONDS - start)) s"
  tally "$name" "$rc_of_last" "$detail_of_last"
}

if [ $# -eq 0 ]; then
  sed -n '2,32p' "$0" | sed 's/^# \{0,1\}//'
  exit 2
fi
if [ "$1" = provision ]; then
  provision
  exit $?
fi
# `all` runs two lanes side by side: the steps whose running is one
# process on one core (libFuzzer, Miri, the qhull oracle, pytest) beside
# the cargo builds and the multi-threaded suites, so neither core idles.
# The second lane's output is printed, whole, after the first lane's;
# its results join the tally.
all() {
  local lane2=$CARGO_TARGET_DIR/ci-lane2
  mkdir -p "$CARGO_TARGET_DIR" && : >"$lane2.log" && : >"$lane2.results"
  (
    for s in $LANE2; do
      run "$s"
      echo "$s $rc_of_last $detail_of_last" >>"$lane2.results"
    done
  ) >"$lane2.log" 2>&1 &
  local pid=$!
  for s in $LANE1; do
    run "$s"
  done
  wait "$pid"
  printf '\n=== the second lane (%s), started at 0 s\n' "$LANE2"
  cat "$lane2.log"
  printf '\n=== both lanes done at %s s\n' "$SECONDS"
  local name rc detail
  while read -r name rc detail; do
    tally "$name" "$rc" "$detail, second lane" >/dev/null
  done <"$lane2.results"
}

if [ "$1" = all ]; then
  all
else
  for s in "$@"; do
    run "$s"
  done
fi
tally_summary
