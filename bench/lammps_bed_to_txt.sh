#!/usr/bin/env bash
# Converts the LAMMPS anchor beds (bed_N_gm.restart, made by the anchors' run_all.sh beds
# stage) into the plain bed files `bulkshift bench --bed` and bulkshift_bench read:
#   line 1: xlo xhi ylo yhi (m); then one line per particle: id x y radius (m), by id.
# Usage: BEDS=DIR bench/lammps_bed_to_txt.sh N [N...]     (needs lmp: scripts/setup.sh --bench-anchor)
set -euo pipefail
BEDS="${BEDS:?set BEDS to the folder holding bed_N_gm.restart}"
cd "$BEDS"
for N in "$@"; do
  lmp -restart2data "bed_${N}_gm.restart" "bed_${N}_gm.data" -log none -screen none
  grep -q '^Atoms # sphere' "bed_${N}_gm.data" || { echo "bed_${N}_gm.data: unexpected atom style" >&2; exit 1; }
  awk '/ xlo xhi$/ {xlo=$1; xhi=$2} / ylo yhi$/ {ylo=$1; yhi=$2} END {print xlo, xhi, ylo, yhi}' "bed_${N}_gm.data" > "bed_${N}.txt"
  # Atoms (sphere): id type diameter density x y z
  awk '/^Atoms/ {inat=1; next} inat && /^[A-Za-z]/ {inat=0} inat && NF>=7 {printf "%s %s %s %.17g\n", $1, $5, $6, $3/2}' \
      "bed_${N}_gm.data" | sort -n -k1,1 >> "bed_${N}.txt"
  echo "bed_${N}.txt: $(($(wc -l < "bed_${N}.txt") - 1)) particles, box $(head -1 "bed_${N}.txt")"
done
