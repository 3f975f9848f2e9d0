# cases/settling_sphere: a 100 um quartz sphere settling in still water (one-way coupling) follows
# its drag law's velocity history, integrated independently by RK4 in compare.py: Schiller-
# Naumann to 2e-5 of the terminal velocity (measured 4.2e-6: the drag rate is held over each DEM
# step), Stokes to 1e-9 (measured 5.4e-11: exact integration, round-off).
source "$(dirname "$0")/../cli/common.inc"
cd "$WORK"
CASE=$SRC/cases/settling_sphere/case.toml
"$TURBID" run "$CASE" -q --set output.plots=false --output sn >/dev/null 2>&1 || fail "Schiller-Naumann run"
/usr/bin/python3 "$SRC/cases/settling_sphere/compare.py" sn --check 2e-5 && pass "Schiller-Naumann history" \
  || fail "Schiller-Naumann history"
"$TURBID" run "$CASE" -q --set output.plots=false --set particles.drag=stokes --output st >/dev/null 2>&1 || fail "Stokes run"
/usr/bin/python3 "$SRC/cases/settling_sphere/compare.py" st --check 1e-9 && pass "Stokes history" || fail "Stokes history"
finish
