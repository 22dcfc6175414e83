#!/usr/bin/env bash
# CI of the Python package: with the build and test tools of a virtual
# environment (GRASPSPAN_VENV, or a fresh one), build and install the
# package as a user would
# (`pip install ./python`), import it, run the test suite (pytest's "no tests
# ran" counts as a failure) and the mesh example on a small data set.
set -euo pipefail
cd "$(dirname "$0")/.."
repo=$(pwd)

# The bindings' Rust code meets the kernel's bar (its own workspace, so the
# root's fmt and clippy runs do not see it).
cargo fmt --check --manifest-path python/Cargo.toml
cargo clippy --manifest-path python/Cargo.toml --all-targets -- -D warnings
cargo clippy --manifest-path python/Cargo.toml --all-targets --no-default-features -- -D warnings

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# The tools come from the environment scripts/ci.sh provision made
# (GRASPSPAN_VENV); run standalone, a fresh one is made here.
if [ -n "${GRASPSPAN_VENV:-}" ] && [ -x "$GRASPSPAN_VENV/bin/python" ]; then
  venv=$GRASPSPAN_VENV
else
  venv="$work/venv"
  python3 -m venv "$venv"
  "$venv/bin/python" -m pip install --quiet --upgrade pip
  # Tests: pytest, hypothesis, numpy; the example: trimesh, matplotlib, tqdm.
  for pkg in maturin pytest hypothesis numpy trimesh matplotlib tqdm; do
    "$venv/bin/python" -m pip install --quiet "$pkg"
  done
fi
py="$venv/bin/python"

"$py" -m pip install ./python
# Import from outside the source tree, so the installed package is the one found.
(cd "$work" && "$py" -c "import graspspan; print('graspspan', graspspan.__version__)")

set +e
(cd "$work" && CI=true "$venv/bin/pytest" "$repo/python/tests" -q -p no:cacheprovider)
status=$?
set -e
if [ "$status" -eq 5 ]; then
  echo "python/ci.sh: pytest collected no tests" >&2
  exit 1
fi
if [ "$status" -ne 0 ]; then
  exit "$status"
fi

(cd "$work" && MPLBACKEND=Agg "$py" "$repo/python/examples/mesh_dataset.py" \
  --grasps 20000 --output "$work/force-closure.png")
test -s "$work/force-closure.png"
echo "python/ci.sh: ok"
