# The checkpoint rotation survives a crash at any point of it, twice in a row (issue 29, item 10):
# the process kills itself (SIGKILL) at each of the five points of write_checkpoint
# (TURBID_CRASH_IN_CHECKPOINT=N, io/checkpoint.cpp): 0 the new files written, unmarked; 1 marked
# complete; 2 the current checkpoint moved to checkpoint.old; 3 the new one renamed into place;
# 4 checkpoint.old unmarked, not yet removed. After each crash a complete checkpoint or
# checkpoint.old must remain; a second run crashing at the same point (the old code then deleted
# .old before its new checkpoint was in place) must leave one too; and a plain restart must then
# finish the run. Every command runs under a timeout.
source "$(dirname "$0")/common.inc"
CASE=$SRC/cases/lock_exchange/case.toml
cd "$WORK"
timeout 120 "$TURBID" run "$CASE" -q --set time.end=0.5 --set output.plots=false --output base >/dev/null 2>&1 \
  || fail "the run to 0.5 s"
restartable() { [ -e "$1/checkpoint/complete" ] || [ -e "$1/checkpoint.old/complete" ]; }
for n in 0 1 2 3 4; do
  rm -rf r$n && cp -r base r$n
  for crash in first second; do
    TURBID_CRASH_IN_CHECKPOINT=$n timeout 120 "$TURBID" run -q --restart r$n --set time.end=1.0 >/dev/null 2>&1
    got=$?
    [ $got = 137 ] && pass "killed at point $n ($crash crash)" || fail "point $n, $crash crash: exit $got, wanted 137 (SIGKILL)"
    restartable r$n && pass "a complete checkpoint remains" || { fail "point $n: no complete checkpoint left"; ls -R r$n; }
  done
  expect_status 0 "point $n: the restart after two crashes finishes" -- timeout 120 "$TURBID" run -q --restart r$n --set time.end=1.0
  [ "$(json r$n/summary.json time)" = 1 ] && pass "at t = 1 s" || fail "point $n: ended at $(json r$n/summary.json time)"
  [ -e r$n/checkpoint/complete ] && [ ! -e r$n/checkpoint.old ] && [ ! -e r$n/checkpoint.tmp ] \
    && pass "one checkpoint left, complete" || { fail "point $n: folders after the run"; ls r$n; }
done
# A damaged checkpoint is refused with exit 2 and what is wrong with it (issue 29, item 18), not
# with std::length_error or std::bad_alloc from a count read as 2^64 or an array of 2^36 values,
# and not with a hint about rank counts: on 2 ranks, a negative scalar count in rank 1's header,
# and in rank 0's file the first array's length (offset 96: magic, 8 counts, time, dt, step, one
# scalar's budget) set to 2^36.
timeout 120 $MPIEXEC -n 2 "$TURBID" run "$CASE" -q --set time.end=0.5 --set output.plots=false --output two >/dev/null 2>&1 \
  || fail "the 2-rank run to 0.5 s"
corrupt() {  # corrupt FOLDER FILE OFFSET FORMAT VALUE
  rm -rf "$1" && cp -r two "$1"
  /usr/bin/python3 -c "import struct,sys; f=open(sys.argv[1],'r+b'); f.seek(int(sys.argv[2])); f.write(struct.pack(sys.argv[3], int(sys.argv[4])))" \
    "$1/checkpoint/$2" "$3" "$4" "$5"
}
corrupt negative rank_0001.bin 36 '<i' -5
expect_status 2 "a negative scalar count in rank 1's file" -- timeout 120 $MPIEXEC -n 2 "$TURBID" run -q --restart negative --set time.end=1
expect_in_stderr "negative/checkpoint/rank_0001.bin is corrupt: its header reads 2 ranks, rank 1, process grid 2 x 1, -5 scalars (the checkpoint is damaged"
corrupt long rank_0000.bin 96 '<Q' 68719476736
expect_status 2 "an array length of 2^36 in rank 0's file" -- timeout 120 $MPIEXEC -n 2 "$TURBID" run -q --restart long --set time.end=1
expect_in_stderr "long/checkpoint/rank_0000.bin is corrupt: an array of 68719476736 values where"
finish
