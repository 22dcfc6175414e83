#!/usr/bin/env bash
# The whole verification run in its bounded form (VERIFICATION.md): every
# fuzz target for GRASPSPAN_FUZZ_RUNS executions (default 10^6), Miri on
# the C layer's tests, the near-degenerate differential slice (10^6 per
# test with GRASPSPAN_CAMPAIGN=1) and the orderings / rigid-motion test,
# through scripts/ci.sh. Ends with "N passed, M failed"; exits non-zero if
# anything failed. Run `scripts/ci.sh provision` once on a fresh machine.
exec bash "$(dirname "$0")/ci.sh" fuzz miri differential orderings
