#!/usr/bin/env bash
# One LAMMPS timed tilt run of the anchor benchmark (comparison command for bulkshift's benchmark).
#
# Usage: bench/lammps_anchor.sh N NP [MODEL]
#   N      particle count of the settled bed (3000, 30000, 100000; other N use 9e7/N steps)
#   NP     MPI ranks (1 = plain lmp; >1 = mpirun --allow-run-as-root -np NP), OMP_NUM_THREADS=1
#   MODEL  gm (granular Hertz-Mindlin, Tsuji e=0.8; default) or hh (gran/hertz/history)
#
# Environment:
#   ANCHORS  reference folder holding run_all.sh and lammps/in.tilt
#            (default: $(dirname $0)/../../shared/reference/anchors)
#   BEDS     folder holding the settled beds bed_<N>_gm.restart (default: $ANCHORS/anchor-logs,
#            run_all.sh's default OUTDIR); e.g. BEDS=/work/anchor-logs
#   LOGDIR   where the LAMMPS log is written (default: ${TMPDIR:-/tmp}); nothing is written in the repo
#
# Steps as in run_all.sh: 30000 / 3000 / 1000 for N = 3000 / 30000 / 100000 (~1e8 particle-steps).
# Prints the CONTACTS_PER_PARTICLE line, the timed run's "Loop time" line and
#   particle_steps_per_s <N*steps/loop_time>
# Exit 2 if the bed does not exist, 1 on other errors.
set -euo pipefail

usage() { sed -n '4,8p' "$0" | sed 's/^# \{0,1\}//' >&2; exit 1; }
[ $# -ge 2 ] && [ $# -le 3 ] || usage
N=$1; NP=$2; MODEL=${3:-gm}
[[ $N =~ ^[1-9][0-9]*$ ]] || { echo "N must be a positive integer" >&2; exit 1; }
[[ $NP =~ ^[1-9][0-9]*$ ]] || { echo "NP must be a positive integer" >&2; exit 1; }
case $MODEL in gm|hh) ;; *) echo "MODEL must be gm or hh" >&2; exit 1;; esac

SCRIPT_DIR="$(cd "$(dirname "$0")" && pwd)"
ANCHORS="${ANCHORS:-$SCRIPT_DIR/../../shared/reference/anchors}"
[ -f "$ANCHORS/lammps/in.tilt" ] || { echo "no decks at $ANCHORS/lammps (set ANCHORS)" >&2; exit 1; }
ANCHORS="$(cd "$ANCHORS" && pwd)"
BEDS="${BEDS:-$ANCHORS/anchor-logs}"
BED="$BEDS/bed_${N}_gm.restart"
if [ ! -s "$BED" ]; then
  echo "bed not found: $BED" >&2
  echo "make it with:  OUTDIR=$BEDS NS=$N bash $ANCHORS/run_all.sh beds" >&2
  echo "(run_all.sh also requires liggghts on PATH; its beds stage is just:" >&2
  echo "  cd $ANCHORS/lammps && lmp -var N $N -var seed 12345 -var model gm -var out $BED -in in.bed -log $BEDS/log.bed_${N}_gm)" >&2
  echo "or point BEDS at the folder that holds bed_${N}_gm.restart, e.g. BEDS=/work/anchor-logs" >&2
  exit 2
fi
BED="$(cd "$(dirname "$BED")" && pwd)/$(basename "$BED")"

case $N in 3000) STEPS=30000;; 30000) STEPS=3000;; 100000) STEPS=1000;; *) STEPS=$((90000000/N));; esac

export OMP_NUM_THREADS=1
if [ "$NP" = 1 ]; then PRE=(); else PRE=(mpirun --allow-run-as-root -np "$NP"); fi
LOGDIR="${LOGDIR:-${TMPDIR:-/tmp}}"
mkdir -p "$LOGDIR"
LOG="$(cd "$LOGDIR" && pwd)/log.lmp.$MODEL.N$N.np$NP.$$"

# run from the deck folder: the decks include in.common / in.contact by relative path
( cd "$ANCHORS/lammps" && "${PRE[@]}" lmp -var bed "$BED" -var model "$MODEL" \
    -var nsteps "$STEPS" -var rate 0.3 -var theta0 0 -var thevery 1000 -var tag bench \
    -in in.tilt -log "$LOG" -screen none ) || { echo "lmp failed, see $LOG" >&2; exit 1; }

grep -q '^TILTDONE' "$LOG" || { echo "timed run did not finish, see $LOG" >&2; exit 1; }
LOOP="$(grep '^Loop time' "$LOG" | tail -1)"   # last Loop time = the timed run (the first is run 0)
grep '^CONTACTS_PER_PARTICLE' "$LOG" | tail -1
echo "$LOOP"
echo "log: $LOG"
awk -v n="$N" -v s="$STEPS" -v line="$LOOP" 'BEGIN {
  split(line, f, " "); t = f[4]; if (t + 0 <= 0) { print "bad loop time" > "/dev/stderr"; exit 1 }
  printf "particle_steps_per_s %.4g\n", n * s / t }'
