#!/usr/bin/env bash
# libFuzzer runs of every input reader (docs/robustness.md). Installs clang and the
# libFuzzer runtime if missing (Debian 12: clang, libclang-rt-14-dev), configures build-fuzz
# with clang and -fsanitize=fuzzer,address,undefined, builds the targets of tests/fuzz/ and
# runs each in turn (one at a time, under nice) for the given time.
#
# Usage: scripts/fuzz.sh [--time SECONDS] [--build-only] [READER ...]
#   --time S       seconds per target (default 60; the documented local run is 600)
#   --build-only   configure and build, do not run
#   READER         material case tilt vessel roll condition rules checkpoint (default: all)
# Environment: BULKSHIFT_FUZZ_DIR (default build-fuzz), FUZZ_ARGS (extra libFuzzer flags).
#
# Each target starts from tests/fuzz/corpus/<reader>/ (the seed corpus, read only) plus
# its working corpus build-fuzz/corpus/<reader>/ (kept between runs). A crash, leak,
# sanitizer report, timeout (10 s per input) or out-of-memory (2 GB) stops that target and
# leaves the input in build-fuzz/artifacts/<reader>/; the script then exits 1. The figures
# of each run (execs, execs/s, coverage) go to build-fuzz/fuzz-summary.txt.
set -euo pipefail
cd "$(dirname "$0")/.."
time_s=60
build_only=0
readers=()
all=(material case tilt vessel roll condition rules checkpoint)
while [ $# -gt 0 ]; do
  case "$1" in
    --time) time_s="${2:?--time needs a number of seconds}"; shift 2 ;;
    --time=*) time_s="${1#--time=}"; shift ;;
    --build-only) build_only=1; shift ;;
    -h|--help) sed -n '2,20p' "$0"; exit 0 ;;
    -*) echo "fuzz.sh: unknown option '$1'" >&2; exit 2 ;;
    *) readers+=("$1"); shift ;;
  esac
done
[[ "$time_s" =~ ^[0-9]+$ ]] || { echo "fuzz.sh: --time: expected whole seconds, got '$time_s'" >&2; exit 2; }
[ ${#readers[@]} -eq 0 ] && readers=("${all[@]}")
for r in "${readers[@]}"; do
  [[ " ${all[*]} " == *" $r "* ]] || { echo "fuzz.sh: unknown reader '$r' (expected one of ${all[*]})" >&2; exit 2; }
done

# ---- packages (as scripts/setup.sh does: only the missing ones) ------------------------
scripts/setup.sh
pkgs=(clang libclang-rt-14-dev)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "fuzz.sh: installing ${missing[*]}" >&2
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

# ---- configure and build ---------------------------------------------------------------
dir="${BULKSHIFT_FUZZ_DIR:-build-fuzz}"
san="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer"
nice -n 15 cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ "-DCMAKE_CXX_FLAGS=$san" \
  -DBULKSHIFT_FUZZ=ON -DBULKSHIFT_OPENMP=OFF -DBULKSHIFT_BENCH=OFF -DBULKSHIFT_GUI=OFF >/dev/null
targets=()
for r in "${readers[@]}"; do targets+=("fuzz_$r"); done
nice -n 15 cmake --build "$dir" --parallel "${BULKSHIFT_FUZZ_JOBS:-2}" --target "${targets[@]}"
[ "$build_only" -eq 1 ] && exit 0

# ---- run, one target at a time ---------------------------------------------------------
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0:allocator_may_return_null=0}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
summary="$dir/fuzz-summary.txt"
printf "%-11s %6s %10s %8s %6s %7s %s\n" reader time_s execs exec/s cov ft result > "$summary"
status=0
for r in "${readers[@]}"; do
  corpus="$dir/corpus/$r"
  artifacts="$dir/artifacts/$r/"
  mkdir -p "$corpus" "$artifacts"
  dict=()
  [ "$r" != checkpoint ] && dict=("-dict=tests/fuzz/json.dict")
  log="$dir/fuzz-$r.log"
  echo "fuzz.sh: fuzz_$r for $time_s s (log $log)" >&2
  set +e
  # shellcheck disable=SC2086
  nice -n 15 "$dir/bin/fuzz_$r" -max_total_time="$time_s" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
    -print_final_stats=1 -artifact_prefix="$artifacts" "${dict[@]}" ${FUZZ_ARGS:-} \
    "$corpus" "tests/fuzz/corpus/$r" >"$log" 2>&1
  rc=$?
  set -e
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
  last=$(grep -E '^#[0-9]+' "$log" | tail -1)
  cov=$(sed -n 's/.* cov: \([0-9]*\).*/\1/p' <<<"$last")
  ft=$(sed -n 's/.* ft: \([0-9]*\).*/\1/p' <<<"$last")
  result=clean
  if [ $rc -ne 0 ]; then
    result="FAILED (exit $rc; see $log and $artifacts)"
    status=1
  fi
  printf "%-11s %6s %10s %8s %6s %7s %s\n" "$r" "$time_s" "${execs:-?}" "${rate:-?}" "${cov:-?}" "${ft:-?}" "$result" >> "$summary"
done
cat "$summary"
exit $status
