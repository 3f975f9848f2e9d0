# I/O failing on one rank ends the run on every rank with exit 1 and the system's reason (issue
# 29, items 1 and 19), instead of leaving the other ranks waiting forever in the next collective
# call: rank 0 cannot write config.resolved.toml (a folder stands in its way: root, which runs
# these tests, ignores a read-only mode), the output folder cannot be created (a file in its
# path), and rank 1 alone cannot write its checkpoint file (a file size limit on that rank only,
# EFBIG, as a full disk or quota there would fail it), where the previous checkpoint must stay
# and continue the run. Every command runs under a timeout, so a hang fails the test.
source "$(dirname "$0")/common.inc"
CASE=$SRC/cases/lock_exchange/case.toml
cd "$WORK"
QUICK=(-q --set time.end=0.5 --set output.plots=false)

mkdir -p blocked/config.resolved.toml.tmp/x
expect_status 1 "2 ranks, rank 0 cannot write config.resolved.toml" -- \
  timeout 60 $MPIEXEC -n 2 "$TURBID" run "$CASE" "${QUICK[@]}" --output blocked --overwrite
expect_in_stderr "cannot create blocked/config.resolved.toml.tmp: Is a directory"
[ ! -e blocked/.turbid.lock ] && pass "the folder's lock is released" || fail "blocked/.turbid.lock left"

touch plainfile
for np in 1 2; do
  expect_status 1 "$np rank(s), an output folder that cannot be created" -- \
    timeout 60 $MPIEXEC -n $np "$TURBID" run "$CASE" "${QUICK[@]}" --output plainfile/run
  expect_in_stderr "cannot create the output folder plainfile/run: Not a directory"
done

# A run to 0.5 s leaves its checkpoint; its continuation to 1 s cannot write rank 1's file (a
# 1 MB file size limit on rank 1; a rank file is 4 MB). Shared-memory transport needs larger
# files than that, so the ranks talk over TCP here.
timeout 120 $MPIEXEC -n 2 "$TURBID" run "$CASE" "${QUICK[@]}" --output run >/dev/null 2>&1 || fail "first run to 0.5 s"
cp run/checkpoint/rank_0001.bin before.bin
LIMITED="trap '' XFSZ; ulimit -f 1000; exec \"$TURBID\" run -q --restart run --set time.end=1.0"
expect_status 1 "rank 1 alone cannot write its checkpoint" -- \
  timeout 120 $MPIEXEC --mca btl self,tcp -n 1 "$TURBID" run -q --restart run --set time.end=1.0 : -n 1 bash -c "$LIMITED"
expect_in_stderr "rank 1: cannot write checkpoint file run/checkpoint.tmp/rank_0001.bin: File too large"
cmp -s before.bin run/checkpoint/rank_0001.bin && [ -e run/checkpoint/complete ] \
  && pass "the previous checkpoint is kept" || fail "the previous checkpoint changed"
[ ! -e run/checkpoint.tmp ] && pass "the partial checkpoint is removed" || fail "run/checkpoint.tmp left"
expect_status 0 "the run continues from the kept checkpoint" -- \
  timeout 120 $MPIEXEC -n 2 "$TURBID" run -q --restart run --set time.end=1.0
[ "$(json run/summary.json time)" = 1 ] && pass "and reaches t = 1 s" || fail "continued run ended at $(json run/summary.json time)"
finish
