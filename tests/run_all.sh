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
# memcheck, and the threaded tests under ThreadSanitizer (tests/sanitize.sh says what each step runs); all gate the run.
EPC_BUILD_DIR="$build" bash tests/sanitize.sh asan valgrind tsan
# A bounded libFuzzer run over the C ABI (60 s, fixed seed: reproducible), gating like the rest: since the magnitude
# bounds on every input and the cap on impact steps (docs/bad_input.md) it draws the full double range and came back clean run after run
# (tests/fuzz/README.md). A failure is a new bug: its input lands in build-fuzz/artifacts/ (copy it to
# tests/fuzz/regressions/, which the ctest fuzz.regressions above replays from then on).
EPC_BUILD_DIR="$build" bash tests/sanitize.sh fuzz
