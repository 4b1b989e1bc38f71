# The shell tests' helpers (sourced by cli_test.sh and hostile_test.sh): counters, and a
# command's exit status and message checked together. Needs $tmp.
pass=0
fail=0
check() {  # check NAME CONDITION-RESULT
  if [ "$2" = 0 ]; then pass=$((pass + 1)); else fail=$((fail + 1)); echo "FAIL: $1"; return 1; fi
}
# expect_exit NAME CODE STDERR-PATTERN -- command…   (the pattern is a grep regex; with
# grep_mode=-F set by the caller, a fixed string)
expect_exit() {
  local name=$1 code=$2 pattern=$3
  shift 4
  "$@" >"$tmp/out" 2>"$tmp/err"
  local rc=$?
  if [ "$rc" != "$code" ]; then echo "FAIL: $name: exit $rc, wanted $code"; cat "$tmp/err"; fail=$((fail + 1)); return; fi
  if [ -n "$pattern" ] && ! grep -q ${grep_mode:-} -- "$pattern" "$tmp/err"; then
    echo "FAIL: $name: stderr lacks '$pattern':"; cat "$tmp/err"; fail=$((fail + 1)); return
  fi
  pass=$((pass + 1))
}
