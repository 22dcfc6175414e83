# The pass/fail tally the check scripts share (sourced, not run):
#   tally NAME STATUS DETAIL   records a finished step and prints
#                              "--- PASS NAME (DETAIL)" or "--- FAIL …";
#   tally_summary              prints the failed steps and "N passed, M failed",
#                              and returns non-zero when any step failed.
passed=0
failed=0
failures=()

tally() {
  local name=$1 rc=$2 detail=$3
  if [ "$rc" -eq 0 ]; then
    passed=$((passed + 1))
    echo "--- PASS $name ($detail)"
  else
    failed=$((failed + 1))
    failures+=("$name")
    echo "--- FAIL $name ($detail, exit $rc)"
  fi
}

tally_summary() {
  if [ ${#failures[@]} -gt 0 ]; then
    printf 'failed: %s\n' "${failures[@]}"
  fi
  echo "$passed passed, $failed failed"
  [ "$failed" -eq 0 ]
}
