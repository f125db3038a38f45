# Fuzzing the C ABI.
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

# The structure-aware harnesses (FuzzedDataProvider, a header of clang's libFuzzer, copied into the build so that any
# compiler can build their replay drivers): fuzz_sequence (call sequences across a family of effect sets),
# fuzz_differential (six evaluations of each step that must agree), fuzz_scene (the scene parser). Each replays
# corpora/<name>/ and regressions/<name>/ (strict) in every build; regressions/open/ is not replayed (its README
# says why: bugs found and not fixed yet).
set(EPC_FUZZ_HARNESSES sequence differential scene)
file(GLOB _epc_fdp /usr/lib/llvm-*/lib/clang/*/include/fuzzer/FuzzedDataProvider.h)
list(SORT _epc_fdp)
list(LENGTH _epc_fdp _epc_fdp_count)
if(_epc_fdp_count GREATER 0)
  list(GET _epc_fdp -1 _epc_fdp_header)
  file(COPY ${_epc_fdp_header} DESTINATION ${CMAKE_CURRENT_BINARY_DIR}/include/fuzzer)
  foreach(h IN LISTS EPC_FUZZ_HARNESSES)
    add_executable(epc_fuzz_${h}_replay fuzz_${h}.cpp replay_main.cpp)
    target_include_directories(epc_fuzz_${h}_replay PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/include)
    target_link_libraries(epc_fuzz_${h}_replay PRIVATE epcontact)
    target_compile_options(epc_fuzz_${h}_replay PRIVATE -Wall -Wextra)
    add_test(NAME fuzz.${h}.corpus COMMAND epc_fuzz_${h}_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpora/${h})
    add_test(NAME fuzz.${h}.regressions COMMAND epc_fuzz_${h}_replay ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${h})
    set_tests_properties(fuzz.${h}.corpus fuzz.${h}.regressions PROPERTIES LABELS "fuzz"
      PASS_REGULAR_EXPRESSION "no invariant violated")
  endforeach()
else()
  message(STATUS "fuzz: FuzzedDataProvider.h (clang) not found: the structure-aware harnesses are not built")
endif()

option(EPC_FUZZ_ENGINE "Build the libFuzzer target epc_fuzz_capi (clang only)" OFF)
if(EPC_FUZZ_ENGINE)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES Clang)
    message(FATAL_ERROR "EPC_FUZZ_ENGINE needs clang (configure with CC=clang CXX=clang++; see tests/fuzz/run_fuzz.sh)")
  endif()
  add_executable(epc_fuzz_capi fuzz_capi.cpp)
  target_link_libraries(epc_fuzz_capi PRIVATE epcontact_static)
  target_compile_options(epc_fuzz_capi PRIVATE -fsanitize=fuzzer)
  target_link_options(epc_fuzz_capi PRIVATE -fsanitize=fuzzer,address,undefined)
  foreach(h IN LISTS EPC_FUZZ_HARNESSES)
    add_executable(epc_fuzz_${h} fuzz_${h}.cpp)
    target_link_libraries(epc_fuzz_${h} PRIVATE epcontact_static)
    target_compile_options(epc_fuzz_${h} PRIVATE -fsanitize=fuzzer)
    target_link_options(epc_fuzz_${h} PRIVATE -fsanitize=fuzzer,address,undefined)
  endforeach()
endif()
