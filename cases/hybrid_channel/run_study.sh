#!/usr/bin/env bash
# The accuracy and cost of the split (issue 25): the hybrid channel with the cut d_cut at 4, 8,
# 12, 20 and 40 um against a reference with every size Eulerian (seven classes), all on one mesh
# and to one end time, then the table of figures.py --study (head position at 10/20/30 s,
# deposit per size group against distance, suspended mass, wall time, each against the
# reference).
#
#   bash cases/hybrid_channel/run_study.sh [quick|coarse] [OUTPUT_DIR] [-- extra turbid options]
#
# quick (default): 144 x 40 x 4 cells, to 30 s; coarse: the case file's 288 x 40 x 8 mesh.
# The classes and the particle bins share the size groups 1-2.3-5.2-12-25-50-100-200 um
# (fine_edges and diagnostics.particle_bins are set per cut), so that every run's deposit and
# suspended mass are compared group by group. Runs go one after the other on NP ranks (default:
# all cores); stop with Ctrl-C and give the same command again to continue (scripts/study_runs.sh).
# Environment: TURBID, NP, JOBS (runs at a time, default 1), MPIEXEC, RUNS (names to run, default all).
set -euo pipefail
HERE=$(cd "$(dirname "$0")" && pwd)
ROOT=$(cd "$HERE/../.." && pwd)
# study_arguments, run_one: scripts/study_runs.sh.
source "$ROOT/scripts/study_runs.sh"
study_arguments quick "$ROOT/runs/hybrid_study" "$@"
NP=${NP:-$(nproc)}
JOBS=${JOBS:-1}
case $RES in
  quick) GRID=(--set "grid.cells=[144,40,4]") ;;
  coarse) GRID=() ;;
  *) echo "usage: $0 [quick|coarse] [OUTPUT_DIR] [-- extra turbid options]" >&2; exit 2 ;;
esac
GRID+=(--set diagnostics.front_scalar=fine_1 --set output.snapshot_interval=0)
[ "$(id -u)" = 0 ] && MPIEXEC="$MPIEXEC --allow-run-as-root --oversubscribe"
mkdir -p "$OUT"

GROUPS_UM=(1 2.3 5.2 12 25 50 100 200)
# The options of the run with cut $1 [um] (>= 200: every size Eulerian).
split_options() {
  /usr/bin/python3 - "$1" "${GROUPS_UM[@]}" <<'PY'
import sys
cut = float(sys.argv[1]); g = [float(x) for x in sys.argv[2:]]
fine = [x for x in g if x < cut] + ([cut] if cut < g[-1] else [g[-1]])
coarse = ([cut] if cut < g[-1] else []) + [x for x in g if x > cut]
um = lambda v: "[" + ",".join(f"{x}e-6" for x in v) + "]"
print(f"--set sediment_inflow.d_cut={cut if cut < g[-1] else 1000}e-6 --set sediment_inflow.fine_edges={um(fine)}")
if len(coarse) > 1:
    print(f"--set diagnostics.particle_bins={um(coarse)}")
PY
}
ALL=("ee:200" "cut12:12" "cut40:40" "cut04:4" "cut20:20" "cut08:8")  # the paper's cut first
START=$(date +%s)
status=0
for entry in "${ALL[@]}"; do
  name=${entry%%:*}; cut=${entry#*:}
  if [ -n "${RUNS:-}" ] && [[ " $RUNS " != *" $name "* ]]; then continue; fi
  read -r -a opts <<< "$(split_options "$cut" | tr '\n' ' ')"
  run_one "$name" "${opts[@]}" &
  while [ "$(jobs -rp | wc -l)" -ge "$JOBS" ]; do wait -n || status=1; done
done
while [ "$(jobs -rp | wc -l)" -gt 0 ]; do wait -n || status=1; done
echo "study runs in $(( $(date +%s) - START )) s -> $OUT"
[ $status = 0 ] || echo "not every run finished: the table shows those that did" >&2
/usr/bin/python3 "$HERE/figures.py" --study "$OUT" || status=1
exit $status
