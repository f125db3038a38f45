#!/usr/bin/env bash
# The one test command (README "Set-up"; .ci/run calls exactly this): installs the Debian packages it needs,
# builds everything, and runs every test with ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash .ci/install-deps.sh
build=${EPC_BUILD_DIR:-build}
jobs=$(nproc)
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release
cmake --build "$build" -j"$jobs"
ctest --test-dir "$build" -j"$jobs" --output-on-failure --timeout 1200
