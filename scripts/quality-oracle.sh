#!/usr/bin/env bash
# The grasp quality measure (Ferrari & Canny, "Planning optimal grasps",
# ICRA 1992: epsilon over the exact wrench disks) against an independent
# oracle: qhull (scipy) on pyramids inscribed in and circumscribed about the
# disks, computed by tests/oracle/quality_oracle.py from the grasp data that
# examples/quality_dump.rs writes next to the library's certified interval.
# Fails on any violation.
#
#   scripts/quality-oracle.sh            bounded slice (CI): 12 force-closure
#                                        grasps per mesh and as many others,
#                                        the degenerate reference families,
#                                        the stored reference brackets
#   scripts/quality-oracle.sh --campaign 250 force-closure grasps per mesh
#                                        (1,000) and all four degenerate-like
#                                        reference families (about 40 min;
#                                        QUALITY_BRACKETS=DIR keeps the qhull
#                                        brackets for reruns, QUALITY_JOBS=N
#                                        sets the worker processes)
#   scripts/quality-oracle.sh --time     median time per force-closure Table I
#                                        grasp of quality (tolerance 1e-2 and
#                                        1e-3) and of qhull on 8- and 32-sided
#                                        pyramids, on the same grasps
set -euo pipefail
cd "$(dirname "$0")/.."
mode=${1:-slice}
export CARGO_TARGET_DIR=${CARGO_TARGET_DIR:-target}
venv=${QUALITY_VENV:-$CARGO_TARGET_DIR/quality-venv}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

if [ ! -x "$venv/bin/python" ]; then
  if ! python3 -m venv "$venv" 2>/dev/null; then
    rm -rf "$venv"
    apt-get update
    DEBIAN_FRONTEND=noninteractive apt-get install -y python3-venv
    python3 -m venv "$venv"
  fi
  "$venv/bin/pip" install --quiet numpy scipy
fi
py="$venv/bin/python"
oracle=tests/oracle/quality_oracle.py

cargo build --release --example quality_dump
dump="$CARGO_TARGET_DIR/release/examples/quality_dump"
stored=()
if [ -f ../shared/reference/quality.txt ]; then
  stored=(--reference-quality ../shared/reference/quality.txt)
fi

case "$mode" in
  slice)
    "$dump" --mesh 12 --seed 3 --out "$work/mesh.txt"
    "$py" "$oracle" "$work/mesh.txt" --jobs 2 --sparse-every 8
    "$dump" --reference tests/data/grasps.txt --labels tests/data/labels.txt --out "$work/ref.txt"
    "$py" "$oracle" "$work/ref.txt" --jobs 2 --select '^degenerate-' --sparse-every 16 "${stored[@]}"
    ;;
  --campaign)
    # With QUALITY_BRACKETS=DIR the qhull brackets are saved there on the
    # first run and reused after (the grasps are the same; the intervals
    # are checked anew), so a new version of the measure is rechecked in
    # minutes.
    keep=()
    if [ -n "${QUALITY_BRACKETS:-}" ]; then mkdir -p "$QUALITY_BRACKETS"; fi
    brackets() {
      if [ -z "${QUALITY_BRACKETS:-}" ]; then return; fi
      local f="$QUALITY_BRACKETS/$1.brackets"
      if [ -s "$f" ]; then keep=(--brackets "$f"); else keep=(--save-brackets "$f"); fi
    }
    "$dump" --mesh 250 --seed 7 --out "$work/mesh.txt"
    brackets mesh
    "$py" "$oracle" "$work/mesh.txt" --jobs "${QUALITY_JOBS:-2}" --sparse-every 8 "${keep[@]}"
    "$dump" --reference tests/data/grasps.txt --labels tests/data/labels.txt --out "$work/ref.txt"
    keep=()
    brackets reference
    "$py" "$oracle" "$work/ref.txt" --jobs "${QUALITY_JOBS:-2}" --select 'degenerate|collinear|fan-plane|mixed' \
      --sparse-every 8 "${stored[@]}" "${keep[@]}"
    ;;
  --time)
    "$dump" --mesh 50 --seed 9 --time 20 --out "$work/mesh.txt"
    "$py" "$oracle" "$work/mesh.txt" --sides 8 --sparse-sides '' --time-qhull 8,32 --time-limit 200
    ;;
  *)
    echo "usage: $0 [--campaign | --time]" >&2
    exit 2
    ;;
esac
