#!/usr/bin/env bash
# What CI's sanitizer stage leaves unchecked, measured (docs/robustness.md, "In CI"): the lines
# of the project's own code (core/, assess/, rules/, cli/) that the tests labelled
# sanitizer_long execute and the tests of CI's sanitizer stage (scripts/sanitize.sh --ci) do
# not. An empty list means that every line those long tests run is also run under ASan and
# UBSan in CI; what is listed is code only they reach.
#
# How: a GCC build with line coverage (--coverage, -O2 -g1, OpenMP on, no GUI, no PDF, no MPI,
# no fuzz targets) in build-cov; it runs the tests of CI's sanitizer stage (ctest labels
# unit|validation|sanitizer_ci but not sanitizer_long) and reads which lines ran (gcov), clears
# the counters, runs the sanitizer_long tests whole and reads them again. The fuzz targets' seed
# corpora, which CI's stage also runs, are not in this build: the stage is under-counted, so a
# listed line may still be reached there; an unlisted one is reached for certain.
#
# Usage: scripts/sanitizer_coverage.sh [--jobs N] [--report-only]
#   --jobs N        build and test N at a time (default 1; 2 on a 2-core machine)
#   --report-only   compare the two line sets of an earlier run (build-cov/coverage/) again
# Environment: BULKSHIFT_COVERAGE_DIR (default build-cov).
# Output: DIR/coverage/ci.lines and DIR/coverage/long.lines (file:line of every executed line),
# DIR/coverage/only-long.txt (the difference, with each line's source), and a summary on stdout.
main() {
set -euo pipefail
cd "$(dirname "$0")/.."
src="$(pwd)"
jobs=1
report_only=0
while [ $# -gt 0 ]; do
  case "$1" in
    --jobs) jobs="${2:?--jobs needs a number}"; shift 2 ;;
    --report-only) report_only=1; shift ;;
    -h|--help) sed -n '2,21p' "$0"; exit 0 ;;
    *) echo "sanitizer_coverage.sh: unknown option '$1' (expected --jobs N or --report-only)" >&2; exit 2 ;;
  esac
done
[[ "$jobs" =~ ^[1-9][0-9]*$ ]] || { echo "sanitizer_coverage.sh: --jobs: expected a whole number >= 1, got '$jobs'" >&2; exit 2; }
dir="${BULKSHIFT_COVERAGE_DIR:-build-cov}"
out="$dir/coverage"
ci_labels="unit|validation|sanitizer_ci"

# Every line of the project's sources that a gcda file under $dir records as executed, one
# "path:line" per line (path relative to the source folder), sorted and unique. A line counts
# as executed when any translation unit ran it (headers are compiled into many).
executed_lines() {
  find "$dir" -name '*.gcda' -print0 |
    xargs -0 -r -n 64 gcov -t 2>/dev/null |
    awk -v root="$src/" '
      /^ *-: *0:Source:/ { f = $0; sub(/^ *-: *0:Source:/, "", f); keep = index(f, root) == 1 &&
                           f ~ ("^" root "(core|assess|rules|cli)/"); if (keep) f = substr(f, length(root) + 1); next }
      keep {
        split($0, p, ":"); c = p[1]; gsub(/ /, "", c); n = p[2]; gsub(/ /, "", n)
        if (c ~ /^[0-9]/) print f ":" n
      }' | sort -u
}

if [ "$report_only" -eq 0 ]; then
  scripts/setup.sh
  nice -n 15 cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_C_COMPILER=gcc -DCMAKE_CXX_COMPILER=g++ \
    "-DCMAKE_CXX_FLAGS=--coverage" "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O2 -g1" \
    "-DCMAKE_EXE_LINKER_FLAGS=--coverage" "-DCMAKE_SHARED_LINKER_FLAGS=--coverage" \
    -DBULKSHIFT_GUI=OFF -DBULKSHIFT_PDF=OFF -DBULKSHIFT_BENCH=OFF -DBULKSHIFT_MPI=OFF \
    -DBULKSHIFT_FUZZ=OFF -DBULKSHIFT_WERROR=OFF >/dev/null
  mapfile -t targets < <(ctest --test-dir "$dir" -L "$ci_labels|sanitizer_long" -N |
                         sed -n 's/^ *Test *#[0-9]*: *\([^.]*\).*/\1/p' | sort -u)
  nice -n 15 cmake --build "$dir" --parallel "$jobs" --target bulkshift "${targets[@]}"
  mkdir -p "$out"
  export OMP_WAIT_POLICY="${OMP_WAIT_POLICY:-passive}"
  find "$dir" -name '*.gcda' -delete
  nice -n 15 ctest --test-dir "$dir" -L "$ci_labels" -LE sanitizer_long --output-on-failure --timeout 3600 -j "$jobs"
  executed_lines > "$out/ci.lines.tmp" && mv "$out/ci.lines.tmp" "$out/ci.lines"
  find "$dir" -name '*.gcda' -delete
  nice -n 15 ctest --test-dir "$dir" -L sanitizer_long --output-on-failure --timeout 3600 -j "$jobs"
  executed_lines > "$out/long.lines.tmp" && mv "$out/long.lines.tmp" "$out/long.lines"
fi

[ -f "$out/ci.lines" ] && [ -f "$out/long.lines" ] ||
  { echo "sanitizer_coverage.sh: $out/ci.lines or $out/long.lines is missing: run without --report-only first" >&2; exit 2; }
comm -13 "$out/ci.lines" "$out/long.lines" > "$out/only-long.lines"
# Each line only the long tests run, with its source text.
while IFS=: read -r f n; do
  printf '%s:%s: %s\n' "$f" "$n" "$(sed -n "${n}p" "$f")"
done < "$out/only-long.lines" > "$out/only-long.txt.tmp"
mv "$out/only-long.txt.tmp" "$out/only-long.txt"
echo "lines run by CI's sanitizer-stage tests: $(wc -l < "$out/ci.lines")"
echo "lines run by the sanitizer_long tests:   $(wc -l < "$out/long.lines")"
echo "of those, not run by CI's stage:         $(wc -l < "$out/only-long.lines") ($out/only-long.txt)"
cut -d: -f1 "$out/only-long.lines" | uniq -c | sort -rn
}
main "$@"
