# cases/particle_channel, short and coarse (144 x 40 x 4 cells, 5 s; the seed paper's plug model
# for bed particles): the particle budget per size bin closes to round-off (injected = suspended
# + bed + out; measured 1.3e-14, bound 1e-10), and the share of each bin's injected mass on the
# bed rises with the grain size (measured 0.10, 0.33, 0.66 for 25-50, 50-100, 100-200 um at 5 s):
# each size settles at its own drag law's speed through the coupled LES. The same on 2 ranks (the
# per-bin sums gathered over the ranks).
source "$(dirname "$0")/../cli/common.inc"
cd "$WORK"
CASE=$SRC/cases/particle_channel/case.toml
ARGS=(--set grid.cells=[144,40,4] --set time.end=5 --set output.snapshot_interval=0 --set particles.bed_drag=plug -q)
"$TURBID" run "$CASE" "${ARGS[@]}" --output one >/dev/null 2>&1 || fail "particle channel run"
/usr/bin/python3 "$SRC/cases/particle_channel/figures.py" one --check && pass "budget closes, bed share rises with size" \
  || fail "particle channel budget and settling order"
$MPIEXEC -n 2 "$TURBID" run "$CASE" "${ARGS[@]}" --output two >/dev/null 2>&1 || fail "particle channel on 2 ranks"
/usr/bin/python3 "$SRC/cases/particle_channel/figures.py" two --check && pass "on 2 ranks too" || fail "particle channel on 2 ranks"
finish
