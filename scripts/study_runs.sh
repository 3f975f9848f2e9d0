# Sourced by a case's run_study.sh: run one run of a study, stoppable and continuable.
# The caller sets HERE (the case folder, with case.toml), OUT (the study folder), TURBID,
# GRID and EXTRA (arrays of turbid options), NP (ranks per run) and MPIEXEC.
# study_arguments RES OUT "$@": the study's command line, [RES] [OUT] [-- turbid options], with
# the given defaults: sets RES, OUT, EXTRA, TURBID and MPIEXEC, and makes Ctrl-C wait for the
# running runs (each writes its checkpoint).
# run_one NAME [turbid options]: skips a finished run, continues one with a checkpoint
# (--restart), starts the others; logs to OUT/NAME.log; returns 1 unless the run finished.
study_arguments() {
  RES=$1 OUT=$2
  shift 2
  if [ $# -gt 0 ] && [ "$1" != "--" ]; then RES=$1; shift; fi
  if [ $# -gt 0 ] && [ "$1" != "--" ]; then OUT=$1; shift; fi
  if [ $# -gt 0 ]; then
    [ "$1" = "--" ] || { echo "$0: unexpected argument '$1' (turbid options go after --)" >&2; exit 2; }
    shift
  fi
  EXTRA=("$@")
  TURBID=${TURBID:-$ROOT/build/turbid}
  MPIEXEC=${MPIEXEC:-mpiexec}
  trap 'echo "interrupted: the runs write their checkpoints; the same command continues the study" >&2; wait; exit 130' INT
}
run_status() {  # the status a run's summary.json records ("" without one)
  [ -f "$1/summary.json" ] && /usr/bin/python3 -c "import json, sys; print(json.load(open(sys.argv[1])).get('status', ''))" \
    "$1/summary.json" || true
}
run_one() {
  local name=$1; shift
  local dir=$OUT/$name status resume=() verb=start
  status=$(run_status "$dir")
  case $status in
    finished) echo "skip  $name (finished; remove $dir to run it again)"; return 0 ;;
    blow-up) echo "FAILED $name earlier (blow-up, see $OUT/$name.log); remove $dir to run it again"; return 1 ;;
  esac
  if [ -f "$dir/checkpoint/rank_0000.bin" ] || [ -f "$dir/checkpoint.old/rank_0000.bin" ]; then
    resume=(--restart "$dir/checkpoint"); verb=resume
  fi
  local cmd=("$TURBID" run "$HERE/case.toml" --output "$dir" --overwrite -q "${GRID[@]}" "$@" "${EXTRA[@]}" "${resume[@]}")
  [ "$NP" -gt 1 ] && cmd=($MPIEXEC -n "$NP" "${cmd[@]}")
  echo "$verb $name"
  [ $verb = start ] && : > "$OUT/$name.log"
  "${cmd[@]}" >> "$OUT/$name.log" 2>&1 || true
  status=$(run_status "$dir")
  case $status in
    finished) echo "done  $name" ;;
    interrupted) echo "stopped $name at its checkpoint (the same command continues it)"; return 1 ;;
    *) echo "FAILED $name (see $OUT/$name.log)"; return 1 ;;
  esac
}
