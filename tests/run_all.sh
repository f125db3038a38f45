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
# The whole suite again under AddressSanitizer + UndefinedBehaviorSanitizer, the C ABI tests under valgrind
# memcheck, and a bounded libFuzzer run over the C ABI (tests/sanitize.sh says what each step runs).
EPC_BUILD_DIR="$build" bash tests/sanitize.sh
