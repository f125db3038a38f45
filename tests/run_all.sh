#!/usr/bin/env bash
# The one test command (README "Set-up"; .ci/run calls exactly this): installs the Debian packages it needs,
# builds everything, and runs every test with ctest. On 2 cores the whole run must stay under 45 minutes: each
# sanitizer step builds only what its own runs need (tests/sanitize.sh). Measured cold on a shared 2-core machine
# (load 12-17: several times CI's wall times, the ratios carry over): release build 1506 s (3054 s of compiling,
# over a third of it the library's kernels), ctest 2158 s wall for 4069 s of tests (LAMMPS 26 %, the Python wheel
# 18 %, FEM 15 %, LIGGGHTS 13 %), tsan 1558 s, fuzz 140 s.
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
# A bounded libFuzzer run over the C ABI (capi 60 s, the other harnesses 40 s each, two at a time; fixed seed:
# reproducible), gating like the rest: since the magnitude
# bounds on every input and the cap on impact steps (docs/bad_input.md) it draws the full double range and came back clean run after run
# (tests/fuzz/README.md). A failure is a new bug: its input lands in build-fuzz/artifacts/ (copy it to
# tests/fuzz/regressions/, which the ctest fuzz.regressions above replays from then on).
EPC_BUILD_DIR="$build" bash tests/sanitize.sh fuzz
