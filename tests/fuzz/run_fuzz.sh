#!/usr/bin/env bash
# Fuzzes the C ABI with libFuzzer: configures a clang build of the library with
# -fsanitize=fuzzer-no-link,address,undefined, builds the harnesses of tests/fuzz only, and runs them, one per core
# at a time: epc_fuzz_capi for SECONDS, epc_fuzz_sequence, epc_fuzz_differential and epc_fuzz_scene for
# EPC_FUZZ_HARNESS_SECONDS each (CI: 60 + 3 x 40 s of fuzzing, about 100 s on 2 cores). Long campaigns over all
# cores: tests/fuzz/campaign.sh.
#   tests/fuzz/run_fuzz.sh [SECONDS]      default $EPC_FUZZ_SECONDS or 60 (CI); e.g. 3600 on demand
# Environment: EPC_FUZZ_BUILD_DIR (default build-fuzz), EPC_FUZZ_JOBS (parallel fuzzing processes, default 1),
# EPC_FUZZ_SEED (default a fixed seed; 0 = random), EPC_FUZZ_HARNESS_SECONDS (default 40),
# EPC_FUZZ_HARNESSES (default "capi sequence differential scene"), EPC_FUZZ_BUILD_ONLY=1 (build, do not run).
# New interesting inputs go to $EPC_FUZZ_BUILD_DIR/corpus (not committed). A crash input is written to
# $EPC_FUZZ_BUILD_DIR/artifacts/: copy it to tests/fuzz/regressions/ so ctest fuzz.regressions replays it.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${EPC_FUZZ_BUILD_DIR:-$root/build-fuzz}
seconds=${1:-${EPC_FUZZ_SECONDS:-60}}
harness_seconds=${EPC_FUZZ_HARNESS_SECONDS:-40}
read -r -a harnesses <<< "${EPC_FUZZ_HARNESSES:-capi sequence differential scene}"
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
# EPC_NO_FLATTEN: inlining left to the compiler under instrumentation, as in the sanitizer builds (batch.hpp says why).
# The vector kernel for AVX2 alone (EPC_VECTOR_TARGETS): the harnesses reach the vector path through the C ABI, and
# its other instruction sets differ only in lane count, which the sanitizer step (all three) covers; the kernel is
# the costliest file of this build.
flags="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g -DEPC_NO_FLATTEN"
CC=clang CXX=clang++ cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_FLAGS="$flags" -DCMAKE_CXX_FLAGS="$flags" -DEPC_FUZZ_ENGINE=ON -DEPC_VECTOR_TARGETS=avx2 \
  -DEPC_BUILD_FORTRAN=OFF -DEPC_BUILD_EXAMPLES=OFF -DEPC_BUILD_CLI=OFF -DEPC_SKIP_TEST_DIRS="$skip_list" >/dev/null
targets=()
for h in "${harnesses[@]}"; do targets+=("epc_fuzz_$h"); done
cmake --build "$build" --target "${targets[@]}" -j"$(nproc)"
[ "${EPC_FUZZ_BUILD_ONLY:-0}" = 1 ] && exit 0

parallel=()
[ "$jobs" -gt 1 ] && parallel=(-jobs="$jobs" -workers="$jobs")
# Harnesses run side by side, one per core (each fuzzing process is single-threaded: run one after another they left
# the other core idle), each with its own seed, time and corpus as before; its output goes to logs/<harness>.log and
# is shown when it ends. CI: capi 60 s beside sequence 40 s, then differential and scene: about 100 s instead of 180.
slots=$(( $(nproc) / jobs )); [ "$slots" -ge 1 ] || slots=1
logs="$build/logs"
mkdir -p "$logs"
run_one() {
  local h=$1 work seeds time status=0
  # capi keeps its historical directories (corpus/, regressions/); the others have corpora/<name>, regressions/<name>.
  if [ "$h" = capi ]; then
    work="$build/corpus" seeds=("$root/tests/fuzz/corpus" "$root/tests/fuzz/regressions") time=$seconds
  else
    work="$build/corpus-$h" seeds=("$root/tests/fuzz/corpora/$h" "$root/tests/fuzz/regressions/$h") time=$harness_seconds
  fi
  mkdir -p "$work" "$build/artifacts/$h"
  ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
    "$build/tests/fuzz/epc_fuzz_$h" -max_total_time="$time" -seed="$seed" -timeout=300 -rss_limit_mb=2048 \
    -print_final_stats=1 "${parallel[@]}" -artifact_prefix="$build/artifacts/$h/" "$work" "${seeds[@]}" \
    > "$logs/$h.log" 2>&1 || status=$?
  echo "$status" > "$logs/$h.status"
}
for h in "${harnesses[@]}"; do
  while [ "$(jobs -rp | wc -l)" -ge "$slots" ]; do wait -n || true; done
  echo "run_fuzz: $h for $([ "$h" = capi ] && echo "$seconds" || echo "$harness_seconds")s with $jobs process(es)"
  rm -f "$logs/$h.status"
  run_one "$h" < /dev/null &
done
wait
status=0
for h in "${harnesses[@]}"; do
  s=$(cat "$logs/$h.status" 2>/dev/null || echo 1)
  if [ "$s" -ne 0 ]; then
    tail -n 80 "$logs/$h.log" >&2
    echo "run_fuzz: $h FAILED (status $s; whole output in $logs/$h.log). Crash inputs:" >&2
    ls -l "$build/artifacts/$h/" >&2
    echo "Copy them to tests/fuzz/regressions/ (ctest fuzz.*regressions replays them) and report the bug." >&2
    status=$s
  else
    echo "run_fuzz: $h: $(grep -E '^(#[0-9]+ +DONE|Done [0-9]+ runs)' "$logs/$h.log" | tail -n 1)" \
      "$(grep -o 'cov: [0-9]* ft: [0-9]*' "$logs/$h.log" | tail -n 1)"
    grep -E '^(stat::number_of_executed_units|epc_fuzz_calls)' "$logs/$h.log" | sed "s/^/run_fuzz: $h: /"
  fi
done
exit "$status"
