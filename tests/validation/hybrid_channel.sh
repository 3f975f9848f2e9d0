# cases/hybrid_channel, short and coarse (144 x 40 x 4 cells, 5 s): one Rosin-Rammler by mass
# split at 12 um into three Eulerian classes and DEM parcels, one bed. The whole sediment budget
# (classes and particles, kg) closes to round-off (measured 1.9e-14, bound 1e-10), and the share of
# each size's inflow on the bed rises with the size across the classes and the particle bins
# (measured 9.1e-5, 4.7e-4, 2.4e-3 for the classes of 1.7, 3.8, 8.6 um; 0.019, 0.069, 0.23, 0.54
# for the bins 12-25, 25-50, 50-100, 100-200 um at 5 s): each size settles at its own speed, as
# a class or as particles, through one LES. The same on 2 ranks.
source "$(dirname "$0")/../cli/common.inc"
cd "$WORK"
CASE=$SRC/cases/hybrid_channel/case.toml
ARGS=(--set grid.cells=[144,40,4] --set time.end=5 --set output.snapshot_interval=0 -q)
"$TURBID" run "$CASE" "${ARGS[@]}" --output one >/dev/null 2>&1 || fail "hybrid channel run"
/usr/bin/python3 "$SRC/cases/hybrid_channel/figures.py" one --check && pass "budget closes, bed share rises with size" \
  || fail "hybrid channel budget and settling order"
$MPIEXEC -n 2 "$TURBID" run "$CASE" "${ARGS[@]}" --output two >/dev/null 2>&1 || fail "hybrid channel on 2 ranks"
/usr/bin/python3 "$SRC/cases/hybrid_channel/figures.py" two --check && pass "on 2 ranks too" || fail "hybrid channel on 2 ranks"
finish
