#!/usr/bin/env bash
# Quick start, step 2: the tests (ctest labels unit and validation; add -L slow for more).
# Builds first if needed. CI runs exactly this (.ci/run), with warnings as errors.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
werror=OFF
[ "${CI:-}" = "true" ] && werror=ON
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DBULKSHIFT_WERROR=$werror >/dev/null
cmake --build build --parallel
# Threads sleep at barriers rather than spin: tests run two at a time on two cores.
export OMP_WAIT_POLICY="${OMP_WAIT_POLICY:-passive}"
ctest --test-dir build -L "${BULKSHIFT_TEST_LABELS:-unit|validation}" --output-on-failure --timeout 900 -j 2
