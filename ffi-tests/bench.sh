#!/usr/bin/env bash
# The C batch filter against the Rust one, on the same Table I grasps: for
# each model, `examples/filter_classes grasps N MODEL` writes the mix's N
# grasps; `ffi-tests/bench_batch` (C, linked with the static library built
# with `capi`) times `graspspan_filter_batch` and `graspspan_filter` on
# them, and `filter_classes batch|mix N MODEL PASSES` times `filter_batch`
# and `filter` on the same grasps in Rust. Thread CPU time, ns per grasp;
# ROUNDS rounds alternate the two programs, and the medians and their
# ratio are printed. A benchmark, not a test: it judges nothing.
#
# Usage: ffi-tests/bench.sh [N] [PASSES] [ROUNDS] [MODELS]
#   defaults 20000 10 3 "spot teapot stanford-bunny rocker-arm".
# Needs cargo and a C compiler (cc). Built in target/bench-c.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root"
n="${1:-20000}"
passes="${2:-10}"
rounds="${3:-3}"
models="${4:-spot teapot stanford-bunny rocker-arm}"
out="$root/target/bench-c"
mkdir -p "$out"
export CARGO_TARGET_DIR="$out"

cargo build --release -q --example filter_classes
cargo rustc --release -q --features capi,std --crate-type staticlib
cc -O2 -std=c11 -Wall -Wextra -Werror -I include -I ffi-tests \
    ffi-tests/bench_batch.c ffi-tests/data.c "$out/release/libgraspspan.a" \
    -lm -lpthread -ldl -o "$out/bench_batch"

ns() { sed -n 's/.* \([0-9.]*\) ns per grasp$/\1/p'; }
answers() { sed -n 's/.*, \([0-9]*\) answers true,.*/\1/p'; }
median() { sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }

printf '%-16s %12s %12s %8s %12s %12s %8s\n' model "batch C" "batch Rust" "C/Rust" \
    "single C" "single Rust" "C/Rust"
for model in $models; do
    grasps="$out/$model.txt"
    "$out/release/examples/filter_classes" grasps "$n" "$model" >"$grasps"
    : >"$out/c.$model" && : >"$out/rb.$model" && : >"$out/cs.$model" && : >"$out/rs.$model"
    for _ in $(seq "$rounds"); do
        c="$("$out/bench_batch" "$grasps" "$passes")"
        printf '%s\n' "$c" | grep '^batch' | ns >>"$out/c.$model"
        printf '%s\n' "$c" | grep '^mix' | ns >>"$out/cs.$model"
        rb_line="$("$out/release/examples/filter_classes" batch "$n" "$model" "$passes")"
        rs_line="$("$out/release/examples/filter_classes" mix "$n" "$model" "$passes")"
        printf '%s\n' "$rb_line" | ns >>"$out/rb.$model"
        printf '%s\n' "$rs_line" | ns >>"$out/rs.$model"
        # The same grasps must get the same answers on both sides.
        counts="$(printf '%s\n%s\n%s\n' "$c" "$rb_line" "$rs_line" | answers | sort -u | wc -l)"
        [ "$counts" = 1 ] || { echo "bench.sh: $model: C and Rust answer differently" >&2; exit 1; }
    done
    cb="$(median <"$out/c.$model")"
    rb="$(median <"$out/rb.$model")"
    cs="$(median <"$out/cs.$model")"
    rs="$(median <"$out/rs.$model")"
    printf '%-16s %12s %12s %8.2f %12s %12s %8.2f\n' "$model" "$cb" "$rb" \
        "$(awk -v a="$cb" -v b="$rb" 'BEGIN { print a / b }')" "$cs" "$rs" \
        "$(awk -v a="$cs" -v b="$rs" 'BEGIN { print a / b }')"
done
echo "ns per grasp (thread CPU time), medians of $rounds rounds of $passes passes over $n grasps"
