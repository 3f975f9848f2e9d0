#!/usr/bin/env bash
# The eight runs of Table 1 (no particles; 5, 12, 20, 30, 40, 50, 100 um) and the figures
# (Fig. 3-7) made from them by tools/paper_channel_figures.py.
#
#   bash cases/paper_channel/run_study.sh [coarse|paper] [OUTPUT_DIR] [-- extra turbid options]
#
# coarse (default): the case file's 288 x 40 x 8 mesh, two runs at a time on one rank each.
# paper: the paper's 1211 x 75 x 31 mesh (days on a laptop), as many runs at a time as there
# are cores (at most eight) on one rank each, or on cores/8 ranks each with more than eight
# cores: on 2 cores two 1-rank runs do 3-5 % more cell-steps per second together than one run
# on both (a fifth more before the 2-rank pressure solve was sped up; cases/paper_channel/README.md,
# "Cost of the fine meshes").
# Environment: TURBID (executable, default build/turbid), JOBS (runs at a time), NP (ranks per
# run), MPIEXEC (default mpiexec).
#
# The study can be stopped and taken up again: Ctrl-C (or SIGTERM to the runs) makes every
# running run write its checkpoint and stop. The same command then skips the runs that have
# finished, continues those with a checkpoint (--restart: the same options must be given again)
# and starts the others. Remove a run's folder to run it afresh.
set -euo pipefail
HERE=$(cd "$(dirname "$0")" && pwd)
ROOT=$(cd "$HERE/../.." && pwd)
# study_arguments, run_one: scripts/study_runs.sh.
source "$ROOT/scripts/study_runs.sh"
study_arguments coarse "$ROOT/runs/paper_channel_study" "$@"
case $RES in
  coarse) GRID=(); JOBS=${JOBS:-2}; NP=${NP:-1} ;;
  paper) GRID=(--set "grid.cells=[1211,75,31]" --set time.end=200 --set "diagnostics.sample_times=[20.0,40.0,200.0]")
    JOBS=${JOBS:-$(( $(nproc) < 8 ? $(nproc) : 8 ))}; NP=${NP:-$(( $(nproc) / JOBS > 1 ? $(nproc) / JOBS : 1 ))} ;;
  *) echo "usage: $0 [coarse|paper] [OUTPUT_DIR] [-- extra turbid options]" >&2; exit 2 ;;
esac
mkdir -p "$OUT"
START=$(date +%s)
RUNS=("none:0" "d005:5e-6" "d012:12e-6" "d020:20e-6" "d030:30e-6" "d040:40e-6" "d050:50e-6" "d100:100e-6")
status=0
for entry in "${RUNS[@]}"; do
  name=${entry%%:*}; d=${entry#*:}
  if [ "$d" = 0 ]; then law=(--set scalars.0.settling_law=constant)  # the same grain, w_s = 0
  else law=(--set scalars.0.diameter=$d); fi
  run_one "$name" "${law[@]}" &
  while [ "$(jobs -rp | wc -l)" -ge "$JOBS" ]; do wait -n || status=1; done
done
while [ "$(jobs -rp | wc -l)" -gt 0 ]; do wait -n || status=1; done
echo "eight runs in $(( $(date +%s) - START )) s -> $OUT"
[ $status = 0 ] || echo "not every run finished: the figures show those that did and how far the others got" >&2
/usr/bin/python3 "$ROOT/tools/paper_channel_figures.py" "$OUT" || status=1
exit $status
