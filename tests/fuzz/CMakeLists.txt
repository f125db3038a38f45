# Fuzzing the C ABI (issue 10).
#  - Every build: `epc_fuzz_replay` runs fuzz_capi.cpp on the committed inputs without libFuzzer: ctests
#    `fuzz.corpus` (corpus/) and `fuzz.regressions` (regressions/, strict), label "fuzz". Under EPC_SANITIZE=ON they
#    run sanitized like the rest.
#  - A clang build configured with EPC_FUZZ_ENGINE=ON (tests/fuzz/run_fuzz.sh does it, with
#    CMAKE_C/CXX_FLAGS = -fsanitize=fuzzer-no-link,address,undefined so the library sources are instrumented too)
#    adds the libFuzzer binary `epc_fuzz_capi`, linked with the static library (ASan's runtime lives in the
#    executable, so the shared library is not used there).
add_executable(epc_fuzz_replay fuzz_capi.cpp replay_main.cpp)
target_link_libraries(epc_fuzz_replay PRIVATE epcontact)
target_compile_options(epc_fuzz_replay PRIVATE -Wall -Wextra)
# The seed corpus, steering around the known bugs listed in fuzz_capi.cpp (as the fuzzer itself does)...
add_test(NAME fuzz.corpus COMMAND epc_fuzz_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
# ...and every input that ever broke an invariant, strictly: each fails until its bug is fixed (regressions/README.md).
add_test(NAME fuzz.regressions COMMAND epc_fuzz_replay ${CMAKE_CURRENT_SOURCE_DIR}/regressions)
set_tests_properties(fuzz.corpus fuzz.regressions PROPERTIES LABELS "fuzz" PASS_REGULAR_EXPRESSION "no invariant violated")
set_tests_properties(fuzz.regressions PROPERTIES ENVIRONMENT "EPC_FUZZ_STRICT=1")

option(EPC_FUZZ_ENGINE "Build the libFuzzer target epc_fuzz_capi (clang only)" OFF)
if(EPC_FUZZ_ENGINE)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES Clang)
    message(FATAL_ERROR "EPC_FUZZ_ENGINE needs clang (configure with CC=clang CXX=clang++; see tests/fuzz/run_fuzz.sh)")
  endif()
  add_executable(epc_fuzz_capi fuzz_capi.cpp)
  target_link_libraries(epc_fuzz_capi PRIVATE epcontact_static)
  target_compile_options(epc_fuzz_capi PRIVATE -fsanitize=fuzzer)
  target_link_options(epc_fuzz_capi PRIVATE -fsanitize=fuzzer,address,undefined)
endif()
