#!/usr/bin/env bash
# The tests under AddressSanitizer and UndefinedBehaviorSanitizer (docs/robustness.md):
# configures build-asan2 with -DBULKSHIFT_SANITIZE=ON (the top-level CMake option: every
# bulkshift target compiles and links with -fsanitize=address,undefined
# -fno-omit-frame-pointer -fno-sanitize-recover=all, here at -O1 with line tables (-g1), so
# any report ends the process with a
# failure), builds, and runs the unit tests; with --validation the validation tests too.
#
# Usage: scripts/sanitize.sh [--validation] [--jobs N] [--exclude REGEX]
#   --exclude REGEX  leave out the tests (and, for the unit run, their builds) matching REGEX
# Environment: BULKSHIFT_SANITIZE_DIR (default build-asan2), BULKSHIFT_WERROR (default OFF:
# warnings are the normal build's business; -O1 gives other, false maybe-uninitialized ones).
set -euo pipefail
cd "$(dirname "$0")/.."
labels="unit"
jobs=1
exclude=""
while [ $# -gt 0 ]; do
  case "$1" in
    --validation) labels="unit|validation"; shift ;;
    --jobs) jobs="${2:?--jobs needs a number}"; shift 2 ;;
    --exclude) exclude="${2:?--exclude needs a regular expression}"; shift 2 ;;
    -h|--help) sed -n '2,12p' "$0"; exit 0 ;;
    *) echo "sanitize.sh: unknown option '$1' (expected --validation, --jobs N or --exclude REGEX)" >&2; exit 2 ;;
  esac
done
scripts/setup.sh
dir="${BULKSHIFT_SANITIZE_DIR:-build-asan2}"
nice -n 15 cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1" -DBULKSHIFT_SANITIZE=ON \
  -DBULKSHIFT_WERROR="${BULKSHIFT_WERROR:-OFF}" -DBULKSHIFT_BENCH=OFF >/dev/null
# Only what the tests to run need: the unit run builds the executables labelled unit (and
# the bulkshift executable the CLI tests start), not the validation tests.
if [ "$labels" = unit ]; then
  mapfile -t targets < <(ctest --test-dir "$dir" -L unit ${exclude:+-E "$exclude"} -N | sed -n 's/^ *Test *#[0-9]*: *//p')
  nice -n 15 cmake --build "$dir" --parallel "$jobs" --target bulkshift "${targets[@]}"
else
  nice -n 15 cmake --build "$dir" --parallel "$jobs"
fi
# Leaks count; a report aborts the test with its stack. Threads sleep at barriers (the
# machine may be shared: docs/performance.md).
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:strict_init_order=1:check_initialization_order=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
export OMP_WAIT_POLICY="${OMP_WAIT_POLICY:-passive}"
nice -n 15 ctest --test-dir "$dir" -L "$labels" ${exclude:+-E "$exclude"} --output-on-failure --timeout 3600 -j "$jobs"
