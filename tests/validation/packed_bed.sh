# cases/packed_bed: fixed spheres (25 % solids, placed at random, ~27 a cell) with water driven
# through by a pressure gradient; the steady superficial velocity satisfies Ergun (1952) at the
# bed's mean fluid fraction within 5 % at Re_p = 0.5-6.5 (measured +1.2 to +1.9 %: the random
# packing's cell-to-cell fraction lets a little more water through than a uniform bed; a uniform
# bed meets Ergun to 2e-7, verification/volume_filtered_test). An Ergun coefficient changed by
# 10 % moves the deviation by 5-10 %.
source "$(dirname "$0")/../cli/common.inc"
cd "$WORK"
/usr/bin/python3 "$SRC/cases/packed_bed/compare.py" "$TURBID" --check 0.05 && pass "packed bed follows Ergun" \
  || fail "packed bed against Ergun"
finish
