# Checkpoint/restart continues bit for bit on the same rank count and process grid: 40 steps straight equal 20
# steps, a restart, and 20 more (the checkpoint files, which hold every field with its ghosts,
# the budgets and the counters, must be byte-identical). A SIGTERM writes a checkpoint and exits
# with 128+15, and the run can be finished from it.
source "$(dirname "$0")/common.inc"
CASE=$SRC/cases/lock_exchange/case.toml
COMMON=(--set grid.cells=[64,16,1] --set domain.length=[0.8,0.1,0.0125] --set output.plots=false -q)
cd "$WORK"
for np in 1 2; do restart_identity $np 40 "$CASE" "${COMMON[@]}"; done

# A checkpoint holds each rank's slab of the process grid it was written on: a restart on another
# grid of the same rank count (2 x 1 and 1 x 2 give slabs of one length on a 24 x 24 x-z grid) is
# refused with the grid to set, and continues on that grid.
CH=(--set grid.cells=[24,12,24] --set output.plots=false -q)
$MPIEXEC -n 2 "$TURBID" run "$SRC/bench/channel/case.toml" "${CH[@]}" --set "grid.ranks=[2,1]" --set time.max_steps=4 \
  --output grid21 >/dev/null 2>&1 || fail "2 x 1 run"
expect_status 2 "restart on another process grid is refused" -- \
  $MPIEXEC -n 2 "$TURBID" run "$SRC/bench/channel/case.toml" "${CH[@]}" --set "grid.ranks=[1,2]" --set time.max_steps=8 \
  --restart grid21/checkpoint
expect_in_stderr "set grid.ranks = [2, 1]"
$MPIEXEC -n 2 "$TURBID" run "$SRC/bench/channel/case.toml" "${CH[@]}" --set "grid.ranks=[2,1]" --set time.max_steps=8 \
  --restart grid21/checkpoint >/dev/null 2>&1 && pass "restart on the grid it was written on" || fail "restart on 2 x 1"

# --restart RUN alone continues from the configuration stored with the checkpoint (here: the
# run's --set overrides are not repeated), bit for bit; the first part's config.resolved.toml is
# kept and the restart adds config.resolved.part2.toml; a change of a physics key is refused
# (exit 2, the key named, the run folder untouched) unless --allow-changes is given.
"$TURBID" run "$CASE" "${COMMON[@]}" --set time.max_steps=20 --output alone >/dev/null 2>&1 || fail "first half"
cp alone/config.resolved.toml first.toml
sums() { (cd "$1" && find . -type f | sort | xargs md5sum); }
sums alone > alone.sums
expect_status 2 "a restart that changes the viscosity is refused" -- "$TURBID" run --restart alone \
  --set fluid.viscosity=2e-6 --set time.max_steps=40
expect_in_stderr "--set fluid.viscosity=2e-6: key 'fluid.viscosity'"
sums alone | cmp -s - alone.sums && pass "the refused restart left the run folder untouched" || fail "run folder changed"
expect_status 0 "--restart RUN alone continues" -- "$TURBID" run --restart alone --set time.max_steps=40 -q
same=1
for f in straight1/checkpoint/rank_*.bin; do cmp -s "$f" "alone/checkpoint/$(basename "$f")" || same=0; done
[ $same = 1 ] && pass "and is bit-identical to the straight run" || fail "restart alone differs from the straight run"
cmp -s first.toml alone/config.resolved.toml && [ -f alone/config.resolved.part2.toml ] \
  && pass "config.resolved.toml of the first part kept, part2 added" || fail "config.resolved files"
[ "$(grep -c '^# .*turbid' alone/run.log)" = 2 ] && pass "run.log has both parts" || fail "run.log"
[ "$(json alone/summary.json case)" = lock_exchange ] && pass "the summary names the case" || fail "summary case"
expect_status 0 "--allow-changes accepts a change" -- "$TURBID" run --restart alone --set fluid.viscosity=2e-6 \
  --set time.max_steps=44 --allow-changes
expect_in_stderr "the restart changes fluid.viscosity"

# SIGTERM: checkpoint and clean exit, then continue to the end.
"$TURBID" run "$CASE" "${COMMON[@]}" --set time.end=1000 --output sig >/dev/null 2>&1 &
pid=$!
for _ in $(seq 50); do [ -f sig/timeseries.csv ] && [ "$(wc -l < sig/timeseries.csv)" -gt 3 ] && break; sleep 0.2; done
kill -TERM $pid
wait $pid
status=$?
[ $status = 143 ] && pass "SIGTERM exits with 143" || fail "SIGTERM exit status $status"
[ -f sig/checkpoint/rank_0000.bin ] && pass "SIGTERM wrote a checkpoint" || fail "no checkpoint after SIGTERM"
"$TURBID" run "$CASE" "${COMMON[@]}" --set time.end=1000 --set time.max_steps=400 --restart sig/checkpoint >/dev/null 2>&1 \
  && pass "run continues from the signal checkpoint" || fail "restart after SIGTERM failed"
finish
