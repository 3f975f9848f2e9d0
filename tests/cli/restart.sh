# Checkpoint/restart continues bit for bit on the same rank count and process grid: 40 steps straight equal 20
# steps, a restart, and 20 more (the checkpoint files, which hold every field with its ghosts,
# the budgets and the counters, must be byte-identical, and so must the outputs: every timeseries
# row, the summary's front speed, Froude number and budgets); on another one, to round-off. A
# SIGTERM writes a checkpoint and exits with 128+15, and the run finished from it is the run that
# never stopped.
source "$(dirname "$0")/common.inc"
CASE=$SRC/cases/lock_exchange/case.toml
COMMON=(--set grid.cells=[64,16,1] --set domain.length=[0.8,0.1,0.0125] --set output.plots=false -q)
cd "$WORK"
for np in 1 2; do
  restart_identity $np 40 "$CASE" "${COMMON[@]}"
  same_outputs straight$np split$np 20 "the continued run's timeseries and summary are the straight run's ($np rank(s))"
done

# A checkpoint continues on another process grid and on another rank count: each cell of the new
# blocks, ghosts included, comes from the block that wrote it. The continued runs agree with the
# run that never stopped to round-off (other FFT plans, other sums), here 1e-10 relative in every
# column of the last timeseries row. 2 x 1 checkpoint, continued on 1 x 2 and on 1 rank; a 1-rank
# checkpoint continued on 2 ranks.
CH=(--set grid.cells=[24,12,24] --set output.plots=false -q)
CHCASE=$SRC/bench/channel/case.toml
$MPIEXEC -n 2 "$TURBID" run "$CHCASE" "${CH[@]}" --set "grid.ranks=[2,1]" --set time.max_steps=8 --output whole21 \
  >/dev/null 2>&1 || fail "2 x 1 run, 8 steps"
"$TURBID" run "$CHCASE" "${CH[@]}" --set time.max_steps=8 --output whole1 >/dev/null 2>&1 || fail "1-rank run, 8 steps"
$MPIEXEC -n 2 "$TURBID" run "$CHCASE" "${CH[@]}" --set "grid.ranks=[2,1]" --set time.max_steps=4 --output grid21 \
  >/dev/null 2>&1 || fail "2 x 1 run"
"$TURBID" run "$CHCASE" "${CH[@]}" --set time.max_steps=4 --output grid1 >/dev/null 2>&1 || fail "1-rank run"
cp -r grid21 to12 && cp -r grid21 to1
expect_status 0 "a 2 x 1 checkpoint continues on 1 x 2" -- $MPIEXEC -n 2 "$TURBID" run --restart to12 --set "grid.ranks=[1,2]" \
  --set time.max_steps=8 -q
expect_status 0 "a 2-rank checkpoint continues on 1 rank" -- "$TURBID" run --restart to1 --set "grid.ranks=[1,1]" --set time.max_steps=8 -q
expect_status 0 "a 1-rank checkpoint continues on 2 ranks" -- $MPIEXEC -n 2 "$TURBID" run --restart grid1 \
  --set time.max_steps=8 -q
same_rows() {  # same_rows A B WHAT: the last timeseries rows of runs A and B agree to 1e-10
  /usr/bin/python3 - "$1" "$2" <<'PY' && pass "$3" || fail "$3"
import csv, sys
a, b = (list(csv.DictReader(open(d + "/timeseries.csv")))[-1] for d in sys.argv[1:3])
worst = max(abs(float(a[k]) - float(b[k])) / max(abs(float(a[k])), abs(float(b[k])), 1e-300) for k in a)
print(f"  largest relative difference {worst:.2e}")
assert a["step"] == b["step"] == "8" and worst < 1e-10, (a, b)
PY
}
same_rows whole21 to12 "continued on 1 x 2 as the 2 x 1 run that never stopped"
same_rows whole21 to1 "continued on 1 rank as the 2 x 1 run that never stopped"
same_rows whole1 grid1 "continued on 2 ranks as the 1-rank run that never stopped"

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
same_outputs straight1 alone 20 "and wrote the straight run's timeseries and summary"
cmp -s first.toml alone/config.resolved.toml && [ -f alone/config.resolved.part2.toml ] \
  && pass "config.resolved.toml of the first part kept, part2 added" || fail "config.resolved files"
[ "$(grep -c '^# .*turbid' alone/run.log)" = 2 ] && pass "run.log has both parts" || fail "run.log"
[ "$(json alone/summary.json case)" = lock_exchange ] && pass "the summary names the case" || fail "summary case"
expect_status 0 "--allow-changes accepts a change" -- "$TURBID" run --restart alone --set fluid.viscosity=2e-6 \
  --set time.max_steps=44 --allow-changes
expect_in_stderr "the restart changes fluid.viscosity"

# SIGTERM: checkpoint and clean exit at whatever step the signal finds, then continue 50 steps
# further, which must give the outputs of as many steps straight.
"$TURBID" run "$CASE" "${COMMON[@]}" --set time.end=1000 --output sig >/dev/null 2>&1 &
pid=$!
for _ in $(seq 50); do [ -f sig/timeseries.csv ] && [ "$(wc -l < sig/timeseries.csv)" -gt 3 ] && break; sleep 0.2; done
kill -TERM $pid
wait $pid
status=$?
[ $status = 143 ] && pass "SIGTERM exits with 143" || fail "SIGTERM exit status $status"
[ -f sig/checkpoint/rank_0000.bin ] && pass "SIGTERM wrote a checkpoint" || fail "no checkpoint after SIGTERM"
stop=$(json sig/summary.json steps | cut -d. -f1)
"$TURBID" run "$CASE" "${COMMON[@]}" --set time.end=1000 --set time.max_steps=$((stop + 50)) --restart sig/checkpoint \
  >/dev/null 2>&1 && pass "run continues from the signal checkpoint (stopped at step $stop)" || fail "restart after SIGTERM failed"
[ "$(json sig/summary.json steps | cut -d. -f1)" = $((stop + 50)) ] && pass "and goes on to step $((stop + 50))" \
  || fail "the continued run stopped at step $(json sig/summary.json steps)"
"$TURBID" run "$CASE" "${COMMON[@]}" --set time.end=1000 --set time.max_steps=$((stop + 50)) --output straight_sig \
  >/dev/null 2>&1 || fail "$((stop + 50)) steps straight"
same_outputs straight_sig sig "$stop" "the run finished after SIGTERM wrote the outputs of the run that never stopped"
finish
