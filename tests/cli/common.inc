# Shared helpers of the shell tests (sourced, not a test itself).
set -u
TURBID=$1
SRC=$2
MPIEXEC=${3:-mpiexec}
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
FAILS=0
pass() { echo "ok: $1"; }
fail() { echo "FAIL: $1"; FAILS=$((FAILS + 1)); }
# expect_status CODE DESCRIPTION -- command...
expect_status() {
  local want=$1 what=$2; shift 3
  "$@" >"$WORK/out" 2>"$WORK/err"
  local got=$?
  if [ "$got" = "$want" ]; then pass "$what (exit $got)"; else fail "$what: exit $got, wanted $want"; cat "$WORK/err"; fi
}
expect_in_stderr() {
  if grep -qF -- "$1" "$WORK/err"; then pass "message names '$1'"; else fail "message lacks '$1':"; cat "$WORK/err"; fi
}
json() { /usr/bin/python3 -c "import json,sys; print(json.load(open(sys.argv[1]))[sys.argv[2]])" "$1" "$2"; }
finish() {
  echo "$FAILS failure(s)"
  [ "$FAILS" = 0 ]
}
# restart_identity NP TOTAL_STEPS CASE ARGS...: runs TOTAL_STEPS straight, and TOTAL_STEPS/2 plus a
# restart to TOTAL_STEPS, on NP ranks, in folders straightNP and splitNP; passes when every
# checkpoint file (fields, and particles where the case has them) is byte-identical.
restart_identity() {
  local np=$1 total=$2 case=$3; shift 3
  local half=$((total / 2))
  run_np() { if [ "$np" = 1 ]; then "$TURBID" "$@"; else $MPIEXEC -n "$np" "$TURBID" "$@"; fi; }
  run_np run "$case" "$@" --set time.max_steps=$total --output straight$np >/dev/null || fail "straight run ($np ranks)"
  run_np run "$case" "$@" --set time.max_steps=$half --output split$np >/dev/null || fail "first half ($np ranks)"
  run_np run "$case" "$@" --set time.max_steps=$total --restart split$np/checkpoint >/dev/null || fail "restart ($np ranks)"
  local same=1 f
  for f in straight$np/checkpoint/rank_*.bin straight$np/checkpoint/particles_*.bin; do
    [ -e "$f" ] || continue  # no particles
    cmp -s "$f" "split$np/checkpoint/$(basename "$f")" || same=0
  done
  [ $same = 1 ] && pass "restart is bit-identical on $np rank(s)" || fail "restart differs on $np rank(s)"
}
