# Input that used to crash, hang or be silently changed (issue 29, items 2-5) is refused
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

# A scalar name that would break the CSV header and the VTK XML (issue 29, item 9).
check_refused "a scalar name with a comma and a quote" "scalars[0].name" -- --set 'scalars.0.name="a,b<"'
# Runs that could never finish (issue 29, item 12): a fixed step of 1e-300 s, an inflow of 1e12 m/s.
check_refused "time.dt = 1e-300 s" time.dt -- --set time.dt=1e-300
timeout 60 "$TURBID" run "$SRC/cases/paper_channel/case.toml" -q --output refused \
  --set 'boundary.x_lo.patch.0.velocity=1e12' >"$WORK/out" 2>"$WORK/err"
[ $? = 2 ] && pass "an inflow of 1e12 m/s is refused (exit 2)" || fail "an inflow of 1e12 m/s ran"
expect_in_stderr "key 'boundary.x_lo.patch[0].velocity'"
[ ! -e refused ] && pass "nothing written" || { fail "a run folder was written"; rm -rf refused; }
# Two runs into one folder (issue 29, item 8): the second is refused while the first runs; a lock
# left by a run that died is taken over.
timeout 120 "$TURBID" run "$CASE" -q --output busy --set time.end=1e4 --set output.plots=false >/dev/null 2>&1 &
first=$!
for _ in $(seq 50); do [ -e busy/.turbid.lock ] && break; sleep 0.1; done
timeout 60 "$TURBID" run "$CASE" -q --output busy --overwrite --set time.end=0.1 >"$WORK/out" 2>"$WORK/err"
[ $? = 2 ] && pass "a second run into a folder in use is refused (exit 2)" || fail "a second run into busy/ ran"
expect_in_stderr "is in use by another run (process "
kill -TERM $first; wait $first 2>/dev/null
[ ! -e busy/.turbid.lock ] && pass "the lock goes with its run" || fail "busy/.turbid.lock left after SIGTERM"
echo "999999999 $(hostname)" > busy/.turbid.lock
timeout 60 "$TURBID" run "$CASE" -q --output busy --overwrite --set time.end=0.1 --set output.plots=false >/dev/null 2>"$WORK/err" \
  && pass "a stale lock is taken over" || { fail "a stale lock blocked the run"; cat "$WORK/err"; }
# A process grid of more ranks than the run has (the old dem.px = 3 aborted inside MPI and left a
# folder): refused on 1 and 2 ranks for a particle-only case, and `check` names the rank count it
# needs, or refuses a grid.ranks that cannot hold the grid or the particles' halo.
BOX=$SRC/cases/dem_settle_box/case.toml
for np in 1 2; do
  timeout 60 $MPIEXEC -n $np "$TURBID" run "$BOX" -q --set "grid.ranks=[3,1]" --output r31 >"$WORK/out" 2>"$WORK/err"
  got=$?
  [ "$got" = 2 ] && pass "grid.ranks = [3, 1] on $np rank(s) refused (exit 2)" || { fail "grid.ranks [3,1] on $np: exit $got"; cat "$WORK/err"; }
  expect_in_stderr "does not match the $np ranks"
  [ ! -e r31 ] && pass "nothing written" || { fail "r31 was written"; rm -rf r31; }
done
timeout 60 "$TURBID" check "$BOX" --set "grid.ranks=[3,1]" >"$WORK/out" 2>"$WORK/err" && grep -q "run it on 3 rank(s)" "$WORK/out" \
  && pass "check names the 3 ranks a grid.ranks = [3, 1] needs" || { fail "check of grid.ranks [3,1]"; cat "$WORK/out" "$WORK/err"; }
timeout 60 "$TURBID" check "$BOX" --set "grid.ranks=[8,1]" >"$WORK/out" 2>"$WORK/err"
[ $? = 2 ] && pass "check refuses grid.ranks = [8, 1] on 8 cells (exit 2)" || fail "check accepted grid.ranks [8,1]"
expect_in_stderr "key 'grid.ranks'"
timeout 60 "$TURBID" check "$BOX" --set "grid.cells=[8,2,32]" --set "grid.ranks=[1,16]" >"$WORK/out" 2>"$WORK/err"
[ $? = 2 ] && pass "check refuses blocks narrower than the particles' halo (exit 2)" || fail "check accepted grid.ranks [1,16]"
expect_in_stderr "narrower than the particles' halo"
# A grid that cannot fit in memory (issue 29, item 6): 10^12 cells are refused before anything is
# allocated or written, with the estimate and the memory available, on 1 and 2 ranks (the ranks
# agree, none waits); `check` refuses it too, and grid.check_memory = false lets it through.
for np in 1 2; do
  timeout 60 $MPIEXEC -n $np "$TURBID" run "$CASE" -q --output huge --set "grid.cells=[10000000,1000,100]" >"$WORK/out" 2>"$WORK/err"
  got=$?
  [ "$got" = 2 ] && pass "10^12 cells on $np rank(s) refused (exit 2)" || { fail "10^12 cells on $np rank(s): exit $got"; cat "$WORK/err"; }
  expect_in_stderr "key 'grid.cells': 10000000 x 1000 x 100 cells need about"
  expect_in_stderr "available (MemAvailable, /proc/meminfo)"
  [ ! -e huge ] && pass "nothing written" || { fail "huge/ was written"; rm -rf huge; }
done
expect_status 2 "check refuses 10^12 cells" -- timeout 60 "$TURBID" check "$CASE" --set "grid.cells=[10000000,1000,100]"
expect_status 0 "check accepts them with grid.check_memory = false" -- \
  timeout 60 "$TURBID" check "$CASE" --set "grid.cells=[10000000,1000,100]" --set grid.check_memory=false
grep -q "^# memory: about 1.6.e+05 GiB per rank on 1 rank(s)" "$WORK/out" && pass "and prints the estimate" \
  || { fail "check's memory line"; head -3 "$WORK/out"; }
# Accepted with a warning naming the key (issue 29, item 12): a settling law outside its range,
# with the particle Reynolds number (Stokes at d = 1 m gives 9e5 m/s), and sample times after
# time.end (a shortened case leaves them out); none for the case as it is.
CHANNEL=$SRC/cases/paper_channel/case.toml
expect_status 0 "Stokes at d = 1 m is accepted" -- timeout 60 "$TURBID" check "$CHANNEL" --set scalars.0.diameter=1.0
expect_in_stderr "warning: key 'scalars[0].diameter': 1 m settles at 901854 m/s by settling_law = \"stokes\", at a particle Reynolds number of 9.01854e+11"
expect_in_stderr "(Schiller-Naumann gives 7.0137 m/s"
expect_status 0 "Schiller-Naumann at d = 1 m is accepted" -- timeout 60 "$TURBID" check "$CHANNEL" --set scalars.0.diameter=1.0 \
  --set scalars.0.settling_law=schiller_naumann
expect_in_stderr "beyond the drag crisis"
expect_status 0 "sample times after time.end are accepted" -- timeout 60 "$TURBID" check "$CHANNEL" --set time.end=5
expect_in_stderr "warning: key 'diagnostics.sample_times': 2 sample time(s) from 20 s on are after time.end = 5 s"
timeout 60 "$TURBID" check "$CHANNEL" >"$WORK/out" 2>"$WORK/err"
[ ! -s "$WORK/err" ] && pass "no warning for the channel case as it is (100 um: Re_p 0.9)" || { fail "warnings for the plain case"; cat "$WORK/err"; }
expect_status 0 "100 um grains are within Stokes's range" -- timeout 60 "$TURBID" check "$CHANNEL" --set scalars.0.diameter=100e-6
[ ! -s "$WORK/err" ] && pass "no warning" || { fail "a warning for 100 um"; cat "$WORK/err"; }
# Causes named up front (issue 29, item 18): a stretching whose smallest cell is below 1/1000 of
# the mean (grid.beta = 20 made a cell of 0 m, 6 left a divergence of 2e-10 at the start, both
# exit 4 "check the boundary conditions"), an initial velocity no step can follow (1e300 m/s).
for beta in 20 6; do
  expect_status 2 "grid.beta = $beta on the channel's 40 rows" -- timeout 60 "$TURBID" check "$CHANNEL" --set grid.beta=$beta
  expect_in_stderr "key 'grid.beta': the stretching: the smallest cell is"
done
expect_status 0 "grid.beta = 5 (1/970 of the mean) runs" -- timeout 60 "$TURBID" run "$CHANNEL" -q --output beta5 \
  --set grid.beta=5 --set time.max_steps=2 --set output.plots=false
expect_status 2 "initial.velocity = [1e300, 0, 0]" -- timeout 60 "$TURBID" run "$CASE" -q --output fast --set "initial.velocity=[1e300,0,0]"
expect_in_stderr "key 'initial.velocity': 1e+300 m/s through cells of"
[ ! -e fast ] && pass "nothing written" || fail "fast/ was written"
# DEM walls take the particles' material unless told otherwise (issue 29, item 13): the resolved
# configuration of a case without [particles.wall_material] carries the first material's E; a
# case that gives the wall's keeps them.
wall_modulus() { /usr/bin/python3 -c "import sys,tomllib; print(tomllib.loads(sys.stdin.read())['particles']['wall_material']['youngs_modulus'])"; }
got=$(timeout 60 "$TURBID" check "$SRC/cases/settling_sphere/case.toml" --set particles.materials.0.youngs_modulus=7e7 2>/dev/null | grep -v '^#' | wall_modulus)
[ "$got" = 70000000.0 ] && pass "a wall without its own material takes the particles' E (7e7)" || fail "wall E $got, wanted 7e7"
got=$(timeout 60 "$TURBID" check "$BOX" --set particles.materials.0.youngs_modulus=7e7 2>/dev/null | grep -v '^#' | wall_modulus)
[ "$got" = 5000000.0 ] && pass "a wall_material given keeps its E (5e6)" || fail "dem_settle_box wall E $got, wanted 5e6"
finish
