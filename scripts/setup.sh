#!/usr/bin/env bash
# Installs the Debian 12 packages bulkshift needs, only those missing. Idempotent; quiet
# when everything is there. Usage: scripts/setup.sh [--gui] [--browser] [--mpi] [--sanitizers] [--bench-anchor]
#   --gui           also the Qt6 packages for bulkshift-gui and the PDF report (with xvfb and
#                   xauth for the screenshot tour, poppler-utils for the PDF text check)
#   --browser       also chromium, for the headless check of the HTML report (CI)
#   --mpi           also OpenMPI (mpirun and the headers), for -DBULKSHIFT_MPI=ON: sweeps over
#                   MPI ranks (docs/mpi.md; CI)
#   --sanitizers    also clang with its sanitizer and libFuzzer runtimes and libomp, for
#                   scripts/sanitize.sh and scripts/fuzz.sh (CI installs everything in one go)
#   --bench-anchor  also LAMMPS and OpenMPI, for the throughput comparison in docs/performance.md
set -euo pipefail
pkgs=(build-essential cmake ninja-build libeigen3-dev libboost-program-options-dev nlohmann-json3-dev
      libgtest-dev libgmock-dev libbenchmark-dev)
for a in "$@"; do
  case "$a" in
    --gui) pkgs+=(qt6-base-dev qt6-svg-dev libgl1-mesa-dev xvfb xauth fonts-dejavu-core poppler-utils) ;;
    --browser) pkgs+=(chromium) ;;
    --mpi) pkgs+=(openmpi-bin libopenmpi-dev) ;;
    --sanitizers) pkgs+=(clang libclang-rt-14-dev libomp-14-dev) ;;
    --bench-anchor) pkgs+=(lammps openmpi-bin) ;;
    *) echo "setup.sh: unknown option '$a' (expected --gui, --browser, --mpi, --sanitizers or --bench-anchor)" >&2; exit 2 ;;
  esac
done
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
echo "setup.sh: installing ${missing[*]}" >&2
SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
