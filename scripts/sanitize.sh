#!/usr/bin/env bash
# The tests under AddressSanitizer and UndefinedBehaviorSanitizer (docs/robustness.md).
# Configures the sanitizer build build-asan2 with clang: -DBULKSHIFT_SANITIZE=ON (every
# bulkshift target compiles and links with -fsanitize=address,undefined
# -fno-omit-frame-pointer -fno-sanitize-recover=all, so any report ends the process with a
# failure) at -O2 with line tables (-g1), OpenMP on, no GUI, and -DBULKSHIFT_FUZZ=ON (libFuzzer's
# coverage instrumentation on the readers' sources only, tests/fuzz/CMakeLists.txt), so that
# the same build also serves the fuzz targets of scripts/fuzz.sh. Builds what the tests need and runs
# the unit tests; with --validation the validation tests too.
#
# Usage: scripts/sanitize.sh [--validation | --ci] [--jobs N] [--exclude REGEX] [--configure-only]
#   --validation      the unit and the validation tests, not only the unit tests
#   --ci              the unit and the validation tests but those labelled sanitizer_long (the
#                     ones that take many minutes here, tests/CMakeLists.txt), and of two of
#                     those one case each (label sanitizer_ci): CI's stage
#   --jobs N          build and test N at a time (default 1; 2 on a 2-core machine)
#   --exclude REGEX   leave out the tests (and their builds) matching REGEX
#   --configure-only  install the packages and configure the build, nothing more
# Environment: BULKSHIFT_SANITIZE_DIR (default build-asan2), BULKSHIFT_WERROR (default OFF:
# warnings are the normal build's business), BULKSHIFT_SANITIZE_OPT (default -O2).
# The whole script is read before it runs (main is called at the end), so that editing it
# while a long run is going does not change that run.
main() {
set -euo pipefail
cd "$(dirname "$0")/.."
labels="unit"
exclude_labels=""
jobs=1
exclude=""
configure_only=0
while [ $# -gt 0 ]; do
  case "$1" in
    --validation) labels="unit|validation"; shift ;;
    --ci) labels="unit|validation|sanitizer_ci"; exclude_labels="sanitizer_long"; shift ;;
    --jobs) jobs="${2:?--jobs needs a number}"; shift 2 ;;
    --exclude) exclude="${2:?--exclude needs a regular expression}"; shift 2 ;;
    --configure-only) configure_only=1; shift ;;
    -h|--help) sed -n '2,22p' "$0"; exit 0 ;;
    *) echo "sanitize.sh: unknown option '$1' (expected --validation, --ci, --jobs N, --exclude REGEX or --configure-only)" >&2; exit 2 ;;
  esac
done
[[ "$jobs" =~ ^[1-9][0-9]*$ ]] || { echo "sanitize.sh: --jobs: expected a whole number >= 1, got '$jobs'" >&2; exit 2; }

# ---- packages: the project's, clang with its sanitizer and libFuzzer runtimes, libomp ----
scripts/setup.sh --sanitizers

# ---- configure -------------------------------------------------------------------------
dir="${BULKSHIFT_SANITIZE_DIR:-build-asan2}"
# A build folder configured with another compiler (the GCC sanitizer build of before) is
# configured afresh: CMake cannot switch compilers in place.
if [ -f "$dir/CMakeCache.txt" ] && ! grep -q '^CMAKE_CXX_COMPILER:[A-Z]*=.*clang++' "$dir/CMakeCache.txt"; then
  echo "sanitize.sh: $dir was configured with another compiler; configuring it afresh with clang" >&2
  rm -rf "$dir/CMakeCache.txt" "$dir/CMakeFiles"
fi
nice -n 15 cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  "-DCMAKE_CXX_FLAGS=" "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=${BULKSHIFT_SANITIZE_OPT:--O2} -g1" \
  -DBULKSHIFT_SANITIZE=ON -DBULKSHIFT_FUZZ=ON -DBULKSHIFT_GUI=OFF -DBULKSHIFT_PDF=OFF -DBULKSHIFT_BENCH=OFF \
  -DBULKSHIFT_WERROR="${BULKSHIFT_WERROR:-OFF}" >/dev/null
[ "$configure_only" -eq 1 ] && exit 0

# ---- build what the tests to run need (and the bulkshift executable the CLI tests start) -
# (a test named binary.Suite.Case runs one case of the binary: tests/CMakeLists.txt)
mapfile -t targets < <(ctest --test-dir "$dir" -L "$labels" ${exclude_labels:+-LE "$exclude_labels"} ${exclude:+-E "$exclude"} -N | sed -n 's/^ *Test *#[0-9]*: *\([^.]*\).*/\1/p' | sort -u)
nice -n 15 cmake --build "$dir" --parallel "$jobs" --target bulkshift "${targets[@]}"

# ---- run -------------------------------------------------------------------------------
# Leaks count; a report aborts the test with its stack. Threads sleep at barriers (the
# machine may be shared: docs/performance.md).
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:strict_init_order=1:check_initialization_order=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
export OMP_WAIT_POLICY="${OMP_WAIT_POLICY:-passive}"
nice -n 15 ctest --test-dir "$dir" -L "$labels" ${exclude_labels:+-LE "$exclude_labels"} ${exclude:+-E "$exclude"} --output-on-failure --timeout 3600 -j "$jobs"
}
main "$@"
