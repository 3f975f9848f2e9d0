# cases/channel_les: a periodic turbulent channel at Re_tau = 180 on its default mesh, 2 ranks,
# time statistics from 70 to 160 s (40.5 h/u_tau, averaged over x, z and both walls), against the
# DNS of Moser, Kim & Mansour (1999) and the log law u+ = ln(y+)/0.41 + 5.2 at every y+ in
# 30-100 of the DNS table:
#  - u+ within 3 % of the DNS: measured 1.0 % and 1.2 % (seeds 7 and 3, 1 rank), 0.7 % and 2.2 %
#    with 22.5 h/u_tau of samples; C_s = 0.1 gives 5.1 %, WALE 6.3 %, 16 x 40 x 16 cells 10 %;
#  - u+ within 6.5 % of the log law: measured 4.2 % and 5.0 % (the DNS itself lies 2.7-4.4 %
#    above it at this Reynolds number, so 5 % would leave the LES 1 % and fail on statistical
#    scatter alone: two seeds differ by 0.8 %);
#  - Re_tau from the mean wall shear within 3 % of the 180 the pressure gradient imposes in a
#    statistically steady channel: measured 180.4 and 180.5.
source "$(dirname "$0")/../cli/common.inc"
cd "$WORK"
CASE=$SRC/cases/channel_les/case.toml
$MPIEXEC -n 2 "$TURBID" run "$CASE" -q --output run >/dev/null 2>&1 || fail "channel run"
/usr/bin/python3 "$SRC/cases/channel_les/figures.py" run --check 0.065 --check-dns 0.03 --check-re-tau 0.03 > report.txt
status=$?
cat report.txt
[ $status = 0 ] && pass "u+ within 3 % of the DNS and 6.5 % of the log law at y+ 30-100, Re_tau within 3 % of 180" ||
  fail "channel profile"
finish
