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
# same_outputs STRAIGHT CONTINUED STOPS WHAT: a run continued from checkpoints (folder CONTINUED,
# stopped and restarted at the steps in STOPS, space-separated) wrote the outputs of the run that
# never stopped (STRAIGHT), bit for bit as far as they are text: every timeseries.csv row the same
# string, in order, once the row each stop adds at its own step is left out (a stop writes one
# unless a row is due there anyway), and every summary.json entry equal except the run's timings and
# identity (command line, start time, wall and CPU seconds, speed, phase times).
same_outputs() {
  /usr/bin/python3 - "$1" "$2" "$3" <<'PY' && pass "$4" || fail "$4"
import json, sys
straight, cont, stops = sys.argv[1], sys.argv[2], {int(s) for s in sys.argv[3].split()}
rows = lambda d: open(d + "/timeseries.csv").read().splitlines()
a, b = rows(straight), rows(cont)
step = b[0].split(",").index("step")
steps_a = {r.split(",")[step] for r in a[1:]}
pending = {str(s) for s in stops} - steps_a  # each stop's own row, once
kept = [b[0]]
for r in b[1:]:
    if r.split(",")[step] in pending:
        pending.discard(r.split(",")[step])
    else:
        kept.append(r)
b = kept
assert len(a) > 3 and a == b, f"timeseries differ ({len(a)} and {len(b)} lines):\n" + "\n".join(
    f"  {x}\n  {y}" for x, y in zip(a, b) if x != y)
volatile = {"command_line", "start_time", "wall_seconds", "cpu_seconds_rank0", "cell_steps_per_second",
            "step_phase_seconds"}
sa, sb = (json.load(open(d + "/summary.json")) for d in (straight, cont))
keys = set(sa) | set(sb)
diff = {k: (sa.get(k), sb.get(k)) for k in keys - volatile if sa.get(k) != sb.get(k)}
assert not diff, f"summaries differ: {diff}"
print(f"  {len(a) - 1} timeseries rows and {len(keys - volatile)} summary entries identical")
PY
}
