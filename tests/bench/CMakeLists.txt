# Smoke tests of the benchmarks (law cost, effect cost), label `bench`. They never assert a timing:
#   bench.laws_smoke, bench.effects_smoke  each benchmark binary runs for milliseconds; its JSON output must name
#                                          every law of the catalogue (every effect variant) with sane counters
#   bench.report_tools                     the report's FEM reader, residual overlap, restitution energies and ratio
#                                          statistics against closed forms, through the compiled laws
#   bench.pair_mixing                      the peers' plain mixing of a pair (bench/pair_mixing.py) against a
#                                          hand-computed pair, and its error table on a closed-form pair FEM
#   bench.report_end_to_end                accuracy_vs_cost.py on the smoke JSON and the FEM data present (both
#                                          references: fem_hemisphere, the default, and fem_data; or none)
if(NOT TARGET epc_bench_laws OR NOT TARGET epc_bench_effects)
  message(STATUS "tests/bench: the benchmark binaries are not built (add bench/ before tests/, EPC_BUILD_BENCH): skipped")
  return()
endif()
find_program(EPC_SYSTEM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT EPC_SYSTEM_PYTHON)
  message(STATUS "tests/bench: no /usr/bin/python3: skipped")
  return()
endif()

get_filename_component(_bench_sources ${CMAKE_CURRENT_SOURCE_DIR}/../../bench ABSOLUTE)
set(_json_laws ${CMAKE_CURRENT_BINARY_DIR}/smoke_laws.json)
set(_json_effects ${CMAKE_CURRENT_BINARY_DIR}/smoke_effects.json)
set(_env "EPCONTACT_LIBRARY=$<TARGET_SONAME_FILE:epcontact>" "EPC_BENCH_SOURCES=${_bench_sources}"
         "EPC_BENCH_LAWS_JSON=${_json_laws}" "EPC_BENCH_EFFECTS_JSON=${_json_effects}"
         "EPC_FEM_DATA=${_bench_sources}/../core/calibration/fem_hemisphere"
         "EPC_FEM_DATA_OLD=${_bench_sources}/../core/calibration/fem_data")

add_test(NAME bench.laws_smoke
  COMMAND ${EPC_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_bench_json.py laws $<TARGET_FILE:epc_bench_laws> ${_json_laws})
add_test(NAME bench.effects_smoke
  COMMAND ${EPC_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_bench_json.py effects $<TARGET_FILE:epc_bench_effects> ${_json_effects})
set_tests_properties(bench.laws_smoke bench.effects_smoke PROPERTIES FIXTURES_SETUP bench_json)

add_test(NAME bench.report_tools
  COMMAND ${EPC_SYSTEM_PYTHON} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_report_tools.py)
add_test(NAME bench.pair_mixing
  COMMAND ${EPC_SYSTEM_PYTHON} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_pair_mixing.py)
add_test(NAME bench.report_end_to_end
  COMMAND ${EPC_SYSTEM_PYTHON} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_report_end_to_end.py)
set_tests_properties(bench.report_end_to_end PROPERTIES FIXTURES_REQUIRED bench_json)

set_tests_properties(bench.laws_smoke bench.effects_smoke bench.report_tools bench.pair_mixing bench.report_end_to_end PROPERTIES
  LABELS "bench" TIMEOUT 300 ENVIRONMENT "${_env}")
