# A run that blows up stops with exit status 4, names the step, time and location, and keeps
# the last good checkpoint: the lock exchange with a fixed step of 0.5 s is stable while the
# fluid is at rest and becomes unstable (CFL ~ 4) as the current accelerates. Checkpoints every
# 0.5 s; the one left behind must restart cleanly with an adaptive step.
source "$(dirname "$0")/common.inc"
CASE=$SRC/cases/lock_exchange/case.toml
cd "$WORK"
COMMON=(--set grid.cells=[128,16,1] --set domain.length=[0.8,0.1,0.00625] --set output.plots=false -q)
expect_status 4 "blow-up detected" -- "$TURBID" run "$CASE" "${COMMON[@]}" --set time.dt=0.5 \
  --set output.checkpoint_interval=0.5 --output blow
expect_in_stderr "blow-up at step"
# The message names the step, the time (step x time.dt), the speed against the limit and the cell
# where the speed is largest: x, y and z of a cell centre inside the 0.8 x 0.1 x 0.00625 m box
# (printed to 4 digits: within 1 % of a cell of a centre, cells 0.00625 m on each axis).
/usr/bin/python3 - "$WORK/err" <<'PY' && pass "the message names the time, the speed and a cell centre in the box" \
  || fail "blow-up message: $(grep blow-up "$WORK/err")"
import re, sys
m = re.search(r"blow-up at step (\d+), t = (\S+) s: \|u\|\+\|v\|\+\|w\| = (\S+) m/s \(limit (\S+)\) "
              r"at x = (\S+), y = (\S+), z = (\S+) m", open(sys.argv[1]).read())
assert m, "no step, time, speed and location in the message"
step, t, speed, limit, *xyz = m.groups()
assert abs(float(t) - 0.5 * int(step)) < 1e-9 and float(speed) > float(limit) > 0, m.group(0)
h = 0.00625
for v, length in zip(map(float, xyz), (0.8, 0.1, 0.00625)):
    assert 0 < v < length and abs(v / h - 0.5 - round(v / h - 0.5)) < 0.01, (v, length)
print("  " + m.group(0))
PY
[ -f blow/checkpoint/rank_0000.bin ] && pass "a checkpoint is kept" || fail "no checkpoint kept"
[ "$(json blow/summary.json status 2>&1)" = "blow-up" ] && pass "summary.json is valid JSON with status blow-up" \
  || fail "summary.json of the blown-up run: $(json blow/summary.json status 2>&1 | tail -1)"
expect_status 0 "restart from the kept checkpoint with an adaptive step" -- "$TURBID" run "$CASE" "${COMMON[@]}" \
  --set time.end=20 --restart blow/checkpoint
finish
