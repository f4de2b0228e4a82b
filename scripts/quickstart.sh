#!/usr/bin/env bash
# Quick start, step 1: install what is missing, build, run the main job on the shipped
# default example (the default loading condition). Results go to out/default/ (see README.md).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build --parallel
./build/bin/bulkshift assess examples/conditions/default.json --out out/default
