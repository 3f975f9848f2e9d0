# A restart or rank layout that cannot work is bad input: exit status 2, a message that says why,
# and nothing written: no new folder, and an existing run's files untouched (a restart re-reads
# the case file, so one without the run's --set grid.cells must fail before it touches the
# run's config.resolved.toml). The interrupt hint is a command that continues the
# run: its --set overrides, and mpiexec -n 2 on two ranks. Input messages say where a key came
# from (--set or the case file), and a folder given as the case is named as such.
source "$(dirname "$0")/common.inc"
CASE=$SRC/cases/lock_exchange/case.toml
COMMON=(--set "grid.cells=[64,16,1]" --set "domain.length=[0.8,0.1,0.0125]" --set output.plots=false)
cd "$WORK"
# Checksums of every file of a run folder, to show that a refused restart left it as it was.
sums() { (cd "$1" && find . -type f | sort | xargs md5sum); }

"$TURBID" run "$CASE" "${COMMON[@]}" -q --set time.max_steps=4 --output base >/dev/null 2>&1 || fail "base run"
sums base > base.sums

expect_status 2 "restart from a missing checkpoint" -- "$TURBID" run "$CASE" "${COMMON[@]}" -q \
  --restart nowhere/checkpoint --output fresh
expect_in_stderr "no such checkpoint folder"
[ ! -e fresh ] && pass "no output folder after a missing checkpoint" || fail "output folder created for a missing checkpoint"

expect_status 2 "restart without the run's grid override" -- "$TURBID" run "$CASE" --set output.plots=false -q \
  --set time.max_steps=8 --restart base/checkpoint
expect_in_stderr "key 'domain.length'"
expect_in_stderr "also changed: grid.cells"
expect_in_stderr "--set overrides"
sums base | cmp -s - base.sums && pass "refused restart left the run folder untouched" \
  || fail "refused restart modified the run folder"

expect_status 2 "grid.ranks that does not match the rank count" -- $MPIEXEC -n 2 "$TURBID" run "$CASE" "${COMMON[@]}" \
  -q --set "grid.ranks=[2,2]" --output r22
expect_in_stderr "grid.ranks"
[ ! -e r22 ] && pass "no output folder after a mismatched grid.ranks" || fail "output folder created for grid.ranks=[2,2]"
expect_status 2 "grid.ranks that splits a one-cell z" -- $MPIEXEC -n 2 "$TURBID" run "$CASE" "${COMMON[@]}" \
  -q --set "grid.ranks=[1,2]" --output r12
expect_in_stderr "key 'grid.ranks'"
expect_in_stderr "grid.cells[2] = 1"
[ ! -e r12 ] && pass "no output folder after grid.ranks=[1,2]" || fail "output folder created for grid.ranks=[1,2]"

expect_status 2 "unknown key from --set" -- "$TURBID" check "$CASE" --set time.ned=5
expect_in_stderr "--set time.ned=5: unknown key 'time.ned'"
expect_status 2 "a folder as the case" -- "$TURBID" check "$SRC/cases/lock_exchange"
expect_in_stderr "is a directory, not a case file"

# The interrupt hint on 2 ranks is a command that continues the run as it was started.
# (long enough that no machine finishes it before the signal: 1e6 s is ~3e6 steps)
$MPIEXEC -n 2 "$TURBID" run "$CASE" "${COMMON[@]}" --set time.end=1e6 --set output.interval=0.5 --output sig >sig.out 2>&1 &
pid=$!
for _ in $(seq 100); do [ -f sig/timeseries.csv ] && [ "$(wc -l < sig/timeseries.csv)" -gt 3 ] && break; sleep 0.2; done
kill -TERM $pid
wait $pid
hint=$(grep -A1 "continue with" sig.out | tail -1 | sed 's/^ *//')
want="mpiexec -n 2 $TURBID run $CASE --set 'grid.cells=[64,16,1]' --set 'domain.length=[0.8,0.1,0.0125]' --set output.plots=false --set time.end=1e6 --set output.interval=0.5 --restart sig/checkpoint"
[ "$hint" = "$want" ] && pass "interrupt hint: $hint" || { fail "interrupt hint"; echo "  got:  $hint"; echo "  want: $want"; }
step=$(sed -n 's/.*checkpoint written at .*(step \([0-9]*\)).*/\1/p' sig.out)
# Run the hint (with this machine's mpiexec flags) for 10 more steps.
eval "${hint/#mpiexec/$MPIEXEC} --set time.max_steps=$((${step:-0} + 10)) -q" >/dev/null 2>&1 \
  && pass "the hinted command continues the run" || fail "the hinted command failed"

# A trailing slash (shell completion) still continues the run in its own folder.
expect_status 0 "restart from RUN/checkpoint/" -- "$TURBID" run "$CASE" "${COMMON[@]}" -q --set time.max_steps=8 \
  --restart base/checkpoint/
[ -f base/summary.json ] && [ ! -e base/checkpoint/summary.json ] && pass "restart wrote into the run folder" \
  || fail "restart from RUN/checkpoint/ wrote elsewhere"
finish
