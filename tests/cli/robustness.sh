# Input that used to crash, hang or be silently changed (issue 29, items 2, 3 and 5) is refused
# with exit 2, the key named and nothing written: stretching = "faces" without its face heights
# (a segfault), grid sizes beyond an int (2^32 + 64 ran as 64 cells), and an end time so far
# beyond the output interval that adding the interval never moved the next output time (a hang
# that ignored SIGTERM). Each command runs under a timeout, so a hang fails the test.
source "$(dirname "$0")/common.inc"
CASE=$SRC/cases/lock_exchange/case.toml
cd "$WORK"
check_refused() {  # check_refused WHAT KEY -- ARGS...
  local what=$1 key=$2; shift 3
  timeout 60 "$TURBID" run "$CASE" -q --output refused "$@" >"$WORK/out" 2>"$WORK/err"
  local got=$?
  [ "$got" = 2 ] && pass "$what (exit 2)" || { fail "$what: exit $got, wanted 2"; cat "$WORK/err"; }
  expect_in_stderr "key '$key'"
  [ ! -e refused ] && pass "nothing written" || { fail "$what: a run folder was written"; rm -rf refused; }
}
check_refused "stretching = faces without y_faces" grid.y_faces -- --set grid.stretching=faces
check_refused "nx beyond an int (2^32 + 64)" grid.cells -- --set "grid.cells=[4294967360,16,1]"
check_refused "nx of 2^31" grid.cells -- --set "grid.cells=[2147483648,16,1]"
check_refused "time.end of 1e30 s against a 0.25 s output interval" output.interval -- --set time.end=1e30
check_refused "time.end of 1e30 s against a 5 s snapshot interval" output.snapshot_interval -- --set time.end=1e30 \
  --set output.interval=1e23
finish
