#!/usr/bin/env bash
# bulkshift against the LAMMPS anchor on the same machine, in turns (A B A B ...), on the
# same settled beds: prints each run's particle-steps/s and the whole-process wall time
# (/usr/bin/time). Usage: BEDS=DIR bench/compare_anchor.sh [REPS]  (default 3)
#   N and ranks/threads: NS="3000 30000 100000" TS="1 2" (environment).
# Needs the beds (bench/lammps_anchor.sh says how) and bed_N.txt (bench/lammps_bed_to_txt.sh).
set -euo pipefail
HERE="$(cd "$(dirname "$0")" && pwd)"
BIN="${BIN:-$HERE/../build/bin/bulkshift}"
REPS="${1:-3}"
BEDS="${BEDS:?set BEDS to the folder with bed_N_gm.restart and bed_N.txt}"
steps_for() { case $1 in 3000) echo 30000;; 30000) echo 3000;; 100000) echo 1000;; *) echo $((90000000/$1));; esac; }
printf "%-8s %-3s %-4s %-10s %14s %10s\n" N T rep code particle_steps_s wall_s
for rep in $(seq 1 "$REPS"); do
  for N in ${NS:-3000 30000 100000}; do
    for T in ${TS:-1 2}; do
      S=$(steps_for "$N")
      out=$( { /usr/bin/time -f "WALL %e" "$BIN" bench --bed "$BEDS/bed_$N.txt" --steps "$S" --threads "$T"; } 2>&1 )
      printf "%-8s %-3s %-4s %-10s %14s %10s\n" "$N" "$T" "$rep" bulkshift \
        "$(echo "$out" | awk '/^particle_steps_per_s/ {print $2}')" "$(echo "$out" | awk '/^WALL/ {print $2}')"
      out=$( { /usr/bin/time -f "WALL %e" env BEDS="$BEDS" "$HERE/lammps_anchor.sh" "$N" "$T" gm; } 2>&1 )
      printf "%-8s %-3s %-4s %-10s %14s %10s\n" "$N" "$T" "$rep" lammps \
        "$(echo "$out" | awk '/^particle_steps_per_s/ {print $2}')" "$(echo "$out" | awk '/^WALL/ {print $2}')"
    done
  done
done
