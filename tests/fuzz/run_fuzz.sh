#!/usr/bin/env bash
# Fuzzes the C ABI with libFuzzer (issue 10): configures a clang build of the library with
# -fsanitize=fuzzer-no-link,address,undefined, builds tests/fuzz/epc_fuzz_capi only, and runs it.
#   tests/fuzz/run_fuzz.sh [SECONDS]      default $EPC_FUZZ_SECONDS or 60 (CI); e.g. 3600 on demand
# Environment: EPC_FUZZ_BUILD_DIR (default build-fuzz), EPC_FUZZ_JOBS (parallel fuzzing processes, default 1),
# EPC_FUZZ_SEED (default a fixed seed; 0 = random).
# New interesting inputs go to $EPC_FUZZ_BUILD_DIR/corpus (not committed). A crash input is written to
# $EPC_FUZZ_BUILD_DIR/artifacts/: copy it to tests/fuzz/regressions/ so ctest fuzz.regressions replays it.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${EPC_FUZZ_BUILD_DIR:-$root/build-fuzz}
seconds=${1:-${EPC_FUZZ_SECONDS:-60}}
jobs=${EPC_FUZZ_JOBS:-1}
# A fixed seed by default, so that the bounded CI run explores the same inputs every time (a failure there is
# reproducible); EPC_FUZZ_SEED=0 lets libFuzzer pick one, as a longer run on demand should.
seed=${EPC_FUZZ_SEED:-20261213}
# -timeout=300: a generous margin. An impact that cannot end stops at the library's own cap (100 contact times, at
# most 10^7 steps, EPC_ERR_NO_CONVERGENCE): well under a second in a release build, a few seconds under the
# sanitizers at worst.

# Only tests/fuzz is configured: the other test folders are not needed for this one target.
skip=()
for d in "$root"/tests/*/; do
  name=$(basename "$d")
  [ "$name" = fuzz ] || skip+=("$name")
done
skip_list=$(IFS=';'; echo "${skip[*]}")
flags="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g"
CC=clang CXX=clang++ cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_FLAGS="$flags" -DCMAKE_CXX_FLAGS="$flags" -DEPC_FUZZ_ENGINE=ON \
  -DEPC_BUILD_FORTRAN=OFF -DEPC_BUILD_EXAMPLES=OFF -DEPC_BUILD_CLI=OFF -DEPC_SKIP_TEST_DIRS="$skip_list" >/dev/null
cmake --build "$build" --target epc_fuzz_capi -j"$(nproc)"

mkdir -p "$build/corpus" "$build/artifacts"
echo "run_fuzz: fuzzing for ${seconds}s with $jobs process(es)"
parallel=()
[ "$jobs" -gt 1 ] && parallel=(-jobs="$jobs" -workers="$jobs")
status=0
ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
  "$build/tests/fuzz/epc_fuzz_capi" -max_total_time="$seconds" -seed="$seed" -timeout=300 -rss_limit_mb=2048 \
  -print_final_stats=1 "${parallel[@]}" -artifact_prefix="$build/artifacts/" \
  "$build/corpus" "$root/tests/fuzz/corpus" "$root/tests/fuzz/regressions" || status=$?
if [ "$status" -ne 0 ]; then
  echo "run_fuzz: FAILED (status $status). Crash inputs:" >&2
  ls -l "$build/artifacts/" >&2
  echo "Copy them to tests/fuzz/regressions/ (ctest fuzz.regressions replays them) and report the bug." >&2
fi
exit "$status"
