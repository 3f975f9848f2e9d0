# Short lock-exchange validation (cases/lock_exchange at half resolution, 256 x 32, to t = 30 s).
# Each front Froude number Fr_H = U_f / sqrt(g'H) is checked twice:
#  - against the literature, a band of +-5 % around the published value
#    (docs/references-lock-exchange.md, section 2):
#      no-slip walls: 0.42, the lock-release fit of Gadal et al. (Fr_0 / sqrt(1 + C_D) =
#        0.5 / sqrt(1.4) [text]; Haertel, Meiburg & Necker 2000 give about the same in 2-D DNS
#        [recalled]): band 0.399-0.441;
#      free-slip walls: Benjamin's (1968) energy-conserving 1/2 is an upper bound, dissipation
#        lowers it "by a few percent" (Shin, Dalziel & Linden 2004 [text]): band 0.475-0.500;
#  - against its regression value within 1 %: the values this script measured on the code of
#    commit 7be79df (tests-strength; Release build; 1 and 2 ranks agree to 12 digits, so the run
#    is deterministic): no-slip 0.404866, free-slip 0.491285, free-slip top 0.407878.
#    A buoyancy 10 % weak (the ratio in advance() scaled by 0.9) gives 0.3829, 0.4658, 0.3859:
#    the old bands (0.38-0.45, 0.46-0.51) accepted the first two; the pins and the new bands
#    reject all three.
# Both symmetric runs (all walls no-slip, all free-slip) are mirror-symmetric: turning the tank
# upside down and swapping heavy and light maps the flow onto itself, so a buoyancy of the wrong
# sign gives the same front speed (measured: equal to 12 digits). The third run breaks that
# symmetry: a no-slip bed under a free-slip top. The heavy current along the bed runs at 0.4079;
# with the sign flipped the c = 1 fluid runs along the free-slip top instead, at 0.4883 (measured
# with a negative excess_density_ratio, and with the buoyancy in advance() negated), which its
# pin and band reject while the symmetric runs still pass. No published value exists for this
# pair of walls; the heavy current feels the no-slip bed, so the no-slip band applies to it, and
# it must lie between the two symmetric runs (the top's friction only slows the return flow:
# measured 0.7 % faster than all no-slip). That ordering also covers the old "free slip is
# faster" check, which the disjoint bands made redundant.
source "$(dirname "$0")/../cli/common.inc"
CASE=$SRC/cases/lock_exchange/case.toml
cd "$WORK"
COMMON=(--set grid.cells=[256,32,1] --set domain.length=[0.8,0.1,0.003125] --set output.plots=false -q)
$MPIEXEC -n 2 "$TURBID" run "$CASE" "${COMMON[@]}" --output noslip || fail "no-slip run"
FS=()
for f in x_lo x_hi y_lo y_hi; do FS+=(--set boundary.$f.type=free_slip); done
$MPIEXEC -n 2 "$TURBID" run "$CASE" "${COMMON[@]}" "${FS[@]}" --output freeslip || fail "free-slip run"
$MPIEXEC -n 2 "$TURBID" run "$CASE" "${COMMON[@]}" --set boundary.y_hi.type=free_slip --output freetop ||
  fail "free-slip-top run"
ns=$(json noslip/summary.json front_froude)
fs=$(json freeslip/summary.json front_froude)
ft=$(json freetop/summary.json front_froude)
echo "front Froude numbers: no-slip $ns, free-slip $fs, free-slip top over a no-slip bed $ft"
in_band() { /usr/bin/python3 -c "import sys; v=float(sys.argv[1]); sys.exit(0 if float(sys.argv[2]) <= v <= float(sys.argv[3]) else 1)" "$@"; }
# near VALUE REF RELTOL: |VALUE / REF - 1| <= RELTOL.
near() { /usr/bin/python3 -c "import sys; v, r, t = map(float, sys.argv[1:]); sys.exit(0 if abs(v / r - 1) <= t else 1)" "$@"; }
in_band "$ns" 0.399 0.441 && pass "no-slip Fr_H $ns in [0.399, 0.441]" || fail "no-slip Fr_H $ns outside [0.399, 0.441]"
in_band "$fs" 0.475 0.500 && pass "free-slip Fr_H $fs in [0.475, 0.500]" || fail "free-slip Fr_H $fs outside [0.475, 0.500]"
in_band "$ft" 0.399 0.441 && pass "free-slip-top Fr_H $ft in [0.399, 0.441]" ||
  fail "free-slip-top Fr_H $ft outside [0.399, 0.441]"
near "$ns" 0.404866 0.01 && pass "no-slip Fr_H $ns within 1 % of 0.404866" || fail "no-slip Fr_H $ns not within 1 % of 0.404866"
near "$fs" 0.491285 0.01 && pass "free-slip Fr_H $fs within 1 % of 0.491285" ||
  fail "free-slip Fr_H $fs not within 1 % of 0.491285"
near "$ft" 0.407878 0.01 && pass "free-slip-top Fr_H $ft within 1 % of 0.407878" ||
  fail "free-slip-top Fr_H $ft not within 1 % of 0.407878"
in_band "$ft" "$ns" "$fs" && pass "free-slip top between all no-slip and all free-slip" ||
  fail "free-slip top $ft not between no-slip $ns and free-slip $fs"
err=$(json noslip/summary.json sediment_budget_relative_error)
in_band "$err" 0 1e-12 && pass "salt conserved ($err)" || fail "salt budget error $err"
finish
