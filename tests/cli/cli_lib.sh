# Shared helpers of the CLI end-to-end scripts (sourced): a scratch directory removed on exit,
# pass/fail counting, and expect_exit CODE FRAGMENT DESCRIPTION COMMAND... which checks a command's
# exit code and that its output contains FRAGMENT.
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
pass() { echo "ok: $1"; }
fail() { echo "FAILED: $1"; failures=$((failures + 1)); }

expect_exit() {
  local code=$1 fragment=$2 what=$3
  shift 3
  local out
  out=$("$@" 2>&1)
  local got=$?
  if [ "$got" != "$code" ]; then fail "$what: exit $got, expected $code: $out"; return; fi
  if [ -n "$fragment" ] && ! grep -qF -- "$fragment" <<<"$out"; then
    fail "$what: output lacks \"$fragment\": $out"; return
  fi
  # Library noise (FORBIDDEN_OUTPUT, an extended regex a caller may set): our message only.
  if [ -n "${FORBIDDEN_OUTPUT:-}" ] && grep -qE -- "$FORBIDDEN_OUTPUT" <<<"$out"; then
    fail "$what: output has a library's own line ($FORBIDDEN_OUTPUT): $out"; return
  fi
  pass "$what"
}
