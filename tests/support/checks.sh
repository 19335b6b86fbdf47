# Sourced by the shell tests: a check's report line under the test's tag, a count of failed checks, and the
# verdict at the end (so every shell test counts and ends the same way).
#   source "$src/tests/support/checks.sh" TAG
#   say "..."; fail "..."; ...; finish
check_tag=$1
failures=0
say() { printf '[%s] %s\n' "$check_tag" "$*"; }
fail() { printf '[%s] FAIL: %s\n' "$check_tag" "$*"; failures=$((failures + 1)); }
# The last line: exit 0 when every check passed, 1 otherwise.
finish() {
  if [[ $failures == 0 ]]; then
    say "all checks passed"
    exit 0
  fi
  say "$failures check(s) failed"
  exit 1
}
# The port in contimo-gateway's JSON "listening" event, read from standard input ("" before that line).
listening_port() { sed -n 's/.*"event":"listening".*"port":\([0-9]*\).*/\1/p' | head -1; }
