#!/usr/bin/env bash
# Memory and undefined-behaviour checks on 2 cores. Each step builds only what its own runs need, and runs one job
# per core. Measured cold on a shared 2-core machine (load 12-17, so several times CI's wall times; the ratios are
# what carries over): the builds are most of every step, and the library's kernels (core/src/batch.cpp, impact.cpp,
# vector_batch.cpp, contact.cpp) the largest part of each (1099 of 3054 s of compiling in the release build; all but
# the tests and the Python extension in the tsan and fuzz builds); valgrind 517 s for 1032 s of memcheck runs (the
# DEM tests 455 s and the effects tests 338 s of them: with two at a time the step is bound by its total, no longer
# by one core); tsan 1558 s of which its ctest 58 s; fuzz 140 s with the library already built, 104 s of it fuzzing
# (was 180 s, one harness after another).
#   asan      the whole test suite built with EPC_SANITIZE=ON (AddressSanitizer + UndefinedBehaviorSanitizer,
#             -fno-sanitize-recover=all) in its own build directory, run by ctest, less the labels that cannot run
#             under ASan (python: the extension would load into an uninstrumented interpreter; fem, peer, lammps:
#             external programs; install: builds a downstream project against the library; bench: timings)
#   valgrind  the C ABI tests (ctest labels core, capi, abi, effects, laws, fuzz: compiled programs calling the
#             public header) of the ordinary build under valgrind memcheck (--leak-check=full), one run per test
#             executable, one valgrind per core at a time. A memcheck error exits 99 (--error-exitcode=99), so it is
#             told apart from a test that fails on its own (reported too; the asan step shows which).
#   tsan      the threaded tests (tests/threads: many threads on one law, one handle per thread, thread-local errors,
#             a shared scene; Python threads on one law with the GIL released) built with gcc
#             -fsanitize=thread in their own build directory (only those targets), run by ctest; any report fails
#   fuzz      tests/fuzz/run_fuzz.sh, bounded to EPC_FUZZ_SECONDS (default 60)
# Usage: bash tests/sanitize.sh [asan] [valgrind] [tsan] [fuzz]   (no argument: all four, in this order)
# Environment: EPC_BUILD_DIR (the ordinary build, default build; built if needed), EPC_SANITIZE_BUILD_DIR
# (default build-sanitize), EPC_TSAN_BUILD_DIR (default build-tsan), EPC_SANITIZE_EXCLUDE (ctest -LE regex), EPC_FUZZ_SECONDS.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
jobs=$(nproc)
build=${EPC_BUILD_DIR:-build}
sanitize_build=${EPC_SANITIZE_BUILD_DIR:-build-sanitize}
tsan_build=${EPC_TSAN_BUILD_DIR:-build-tsan}
exclude=${EPC_SANITIZE_EXCLUDE:-python|fem|peer|lammps|install|bench}
steps=("$@")
[ ${#steps[@]} -eq 0 ] && steps=(asan valgrind tsan fuzz)
python=/usr/bin/python3

elapsed() { echo "sanitize: $1 took $(( $(date +%s) - $2 )) s"; }

run_asan() {
  local t0; t0=$(date +%s)
  # Benchmarks and the LAMMPS example are left out of this build: timings mean nothing under ASan, and their
  # ctests are excluded below anyway (bench, lammps), so building them would only cost CI time. EPC_SANITIZE itself
  # leaves out what no sanitized test runs (the ABI dump copy, the static library, the checkpoint writer, the soak
  # driver; CMakeLists.txt, tests/abi): 111 compiles, was 129, about 13 % of the build by the per-file costs of a cold
  # release build (ninja log: 378 of 2900 s).
  # -O1, as the sanitizers' documentation advises: full speed is not the point here. The instrumented build of the
  # template-heavy kernels (every law × every effect combination) dominated this step (16 min at -O3, 14.6 at -O1)
  # until EPC_SANITIZE stopped flattening them (EPC_NO_FLATTEN, batch.hpp): step 877 s -> 447 s, build about 4 min.
  cmake -S . -B "$sanitize_build" -DCMAKE_BUILD_TYPE=Release -DEPC_SANITIZE=ON -DEPC_BUILD_BENCH=OFF \
    -DCMAKE_CXX_FLAGS_RELEASE="-O1 -DNDEBUG" -DCMAKE_C_FLAGS_RELEASE="-O1 -DNDEBUG" \
    -DCMAKE_Fortran_FLAGS_RELEASE="-O1" -DEPC_SKIP_EXAMPLE_DIRS=lammps >/dev/null
  cmake --build "$sanitize_build" -j"$jobs"
  # detect_leaks: LeakSanitizer too; the stress suites run at full size (a few seconds under ASan).
  # No strict_string_checks: libgfortran hands strndup() Fortran strings that carry their length and no NUL,
  # which that option reports as overflows (a false positive in every Fortran test).
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 \
  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    ctest --test-dir "$sanitize_build" -j"$jobs" --output-on-failure --timeout 600 -LE "$exclude"
  elapsed "ASan+UBSan ctest" "$t0"
}

run_valgrind() {
  local t0; t0=$(date +%s)
  if [ ! -f "$build/CMakeCache.txt" ]; then cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null; fi
  cmake --build "$build" -j"$jobs"
  # The executables behind the capi/abi ctests, each once: a GoogleTest binary runs whole (ctest runs it once per
  # test case, which under valgrind would cost a start-up each), any other test runs its own command line.
  local list; list=$(mktemp)
  ctest --test-dir "$build" -L 'core|capi|abi|effects|laws|fuzz' --show-only=json-v1 | "$python" -c '
import json, shlex, sys
seen, whole, single = set(), [], []
for t in json.load(sys.stdin)["tests"]:
    cmd = t.get("command") or []
    props = {p["name"]: p["value"] for p in t.get("properties", [])}
    environment = list(props.get("ENVIRONMENT", []))
    if cmd and cmd[0].rsplit("/", 1)[-1] == "env":
        # "env NAME=VALUE... program": memcheck does not follow exec, so it would check env(1) and run the program
        # natively. The assignments join the environment and the program itself runs under valgrind.
        rest = cmd[1:]
        while rest and "=" in rest[0] and not rest[0].startswith("-"):
            environment.append(rest.pop(0))
        if not rest or rest[0].startswith("-"):
            continue  # env with options (-u): only under expect_failure.sh, skipped below anyway
        cmd = rest
    if not cmd or cmd[0].endswith(("python3", "python", "sh", "bash", "cmake", "ctest")):
        continue  # scripts: nothing of ours to check under memcheck
    if "--subroutine" in cmd and "--threads" not in cmd:
        continue  # the user-subroutine host: its two-thread run makes every call of the one-thread run, on two threads
    gtest = any(a.startswith("--gtest_filter") for a in cmd)
    key = cmd[0] if gtest else tuple(cmd)
    if key in seen:
        continue
    seen.add(key)
    run = [cmd[0]] if gtest else cmd
    env = " ".join(shlex.quote(e) for e in environment)
    cwd = props.get("WORKING_DIRECTORY", ".")
    line = shlex.quote(cwd) + "\x1f" + env + "\x1f" + " ".join(shlex.quote(a) for a in run)  # \x1f: empty fields survive
    (whole if gtest else single).append(line)
# The GoogleTest binaries first: they are the long runs, and started first they pack best onto the parallel slots.
print("\n".join(whole + single))
' > "$list"
  # Memcheck runs one thread at a time: one valgrind per core ($jobs at once), each job's status, time and stderr kept
  # in $results and reported in list order once all have ended.
  local memcheck=0 failing=0 count=0 cwd env cmd status seconds k results
  results=$(mktemp -d)
  while IFS=$'\x1f' read -r cwd env cmd; do
    count=$((count + 1))
    while [ "$(jobs -rp | wc -l)" -ge "$jobs" ]; do wait -n || true; done
    printf '%s\n' "$cmd" > "$results/$count.cmd"
    (
      t1=$(date +%s) status=0
      (cd "$cwd" && eval "env EPC_STRESS_SCALE=0.01 $env valgrind -q --error-exitcode=99 --leak-check=full \
          --errors-for-leak-kinds=definite,indirect --show-leak-kinds=definite,indirect $cmd" >/dev/null \
          2>"$results/$count.err") || status=$?
      echo "$status $(( $(date +%s) - t1 ))" > "$results/$count.status"
    ) < /dev/null &
  done < "$list"
  wait
  for k in $(seq 1 "$count"); do
    cmd=$(cat "$results/$k.cmd")
    read -r status seconds < "$results/$k.status"
    echo "sanitize: valgrind ${seconds} s: $cmd"
    if [ "$status" -eq 99 ]; then
      cat "$results/$k.err" >&2
      echo "sanitize: valgrind found memory errors in: $cmd" >&2
      memcheck=$((memcheck + 1))
    elif [ "$status" -ne 0 ]; then
      cat "$results/$k.err" >&2
      echo "sanitize: (test failures, no memory error, under valgrind: $cmd)" >&2
      failing=$((failing + 1))
    fi
  done
  rm -rf "$results"
  rm -f "$list"
  echo "sanitize: valgrind ran $count executables: $memcheck with memory errors, $failing with failing tests"
  elapsed "valgrind" "$t0"
  [ "$memcheck" -eq 0 ] && [ "$failing" -eq 0 ]
}

run_tsan() {
  local t0; t0=$(date +%s)
  # Only tests/threads and what it links (tests/support) are configured, and only their targets built: the
  # library's own sources are instrumented too (CMAKE_*_FLAGS), at -O1 without the kernels' flattening, as for ASan.
  local skip=() d name
  for d in tests/*/; do
    name=$(basename "$d")
    case "$name" in threads|support) ;; *) skip+=("$name") ;; esac
  done
  # GCC's TSan: its runtime is a shared library (libtsan.so.2), which libepcontact.so (linked with --no-undefined)
  # needs, and which Debian's uninstrumented python3 accepts preloaded; clang 14's shared TSan runtime crashes at
  # start-up on this system (glibc 2.36).
  # The vector kernel for AVX2 alone (EPC_VECTOR_TARGETS): a race does not depend on the lane count, and the kernel
  # compiled for three instruction sets was the costliest part of this step's build.
  local flags="-fsanitize=thread -fno-omit-frame-pointer -g -O1 -DNDEBUG -DEPC_NO_FLATTEN"
  CC=gcc CXX=g++ cmake -S . -B "$tsan_build" -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_C_FLAGS_RELEASE="$flags" -DCMAKE_CXX_FLAGS_RELEASE="$flags" \
    -DCMAKE_EXE_LINKER_FLAGS=-fsanitize=thread -DCMAKE_SHARED_LINKER_FLAGS=-fsanitize=thread \
    -DCMAKE_MODULE_LINKER_FLAGS=-fsanitize=thread \
    -DEPC_BUILD_FORTRAN=OFF -DEPC_BUILD_EXAMPLES=OFF -DEPC_BUILD_CLI=OFF -DEPC_BUILD_BENCH=OFF -DEPC_VECTOR_TARGETS=avx2 \
    -DEPC_SKIP_TEST_DIRS="$(IFS=';'; echo "${skip[*]}")" -DEPC_TSAN_PYTHON=ON -DPython3_EXECUTABLE="$python" >/dev/null
  cmake --build "$tsan_build" --target epc_thread_tests epc_tsan_python_core -j"$jobs"
  # halt_on_error: the first report fails its test (exit code 66), so "0 reports" is what a green step means.
  TSAN_OPTIONS="halt_on_error=1 exitcode=66 second_deadlock_stack=1" \
    ctest --test-dir "$tsan_build" -j"$jobs" --output-on-failure --timeout 600
  elapsed "ThreadSanitizer ctest" "$t0"
}

run_fuzz() {
  local t0; t0=$(date +%s)
  bash tests/fuzz/run_fuzz.sh "${EPC_FUZZ_SECONDS:-60}"
  elapsed "fuzzing" "$t0"
}

for step in "${steps[@]}"; do
  case "$step" in
    asan) run_asan ;;
    valgrind) run_valgrind ;;
    tsan) run_tsan ;;
    fuzz) run_fuzz ;;
    *) echo "sanitize: unknown step $step (asan, valgrind, tsan, fuzz)" >&2; exit 2 ;;
  esac
done
