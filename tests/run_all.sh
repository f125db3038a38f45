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
# The whole suite again under AddressSanitizer + UndefinedBehaviorSanitizer and the C ABI tests under valgrind
# memcheck (tests/sanitize.sh says what each step runs); both gate the run.
EPC_BUILD_DIR="$build" bash tests/sanitize.sh asan valgrind
# A bounded libFuzzer run over the C ABI. It still finds new inputs (see tests/fuzz/regressions/README.md), so for
# now it reports without gating: every input it ever found is replayed by the gating ctests fuzz.corpus and
# fuzz.regressions above. Make it gate (drop the `|| ...`) once a few runs in a row come back clean.
EPC_BUILD_DIR="$build" bash tests/sanitize.sh fuzz || echo "fuzz: the bounded run found an input (not gating yet): see above"
