# The Rathbone-type law and the fem_table reference against held-out FEM, and the comparison-set laws (jackson_green, brake, kogut_etsion,
# walton_braun, luding) against their sources' closed
# forms and the invariants every law owes a host, through the public C header only.
add_executable(epc_law_tests
  law_reference.cpp
  fem_csv.cpp
  test_catalogue.cpp
  test_jackson_green.cpp
  test_kogut_etsion.cpp
  test_brake.cpp
  test_walton_braun.cpp
  test_luding.cpp
  test_invariants.cpp
  test_rathbone.cpp
  test_rathbone_hemisphere.cpp
  test_fem_table.cpp
  test_beyond_grid.cpp
  test_parameters.cpp
  test_time_step.cpp
)
target_link_libraries(epc_law_tests PRIVATE epcontact GTest::gtest_main)
# The generated calibration constants (core/include/epcontact/core/calibration/*.hpp, plain constexpr numbers), for
# tests that check a law against the formula its docs state with those constants.
target_include_directories(epc_law_tests PRIVATE ${PROJECT_SOURCE_DIR}/core/include)
target_compile_options(epc_law_tests PRIVATE -Wall -Wextra)
target_compile_definitions(epc_law_tests PRIVATE EPC_FEM_DATA_DIR="${PROJECT_SOURCE_DIR}/core/calibration/fem_data"
                                                  EPC_FEM_HEMISPHERE_DIR="${PROJECT_SOURCE_DIR}/core/calibration/fem_hemisphere"
                                                  EPC_FEM_PAIRS_DIR="${PROJECT_SOURCE_DIR}/core/calibration/fem_pairs"
                                                  EPC_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs"
                                                  EPC_CORE_INCLUDE_DIR="${PROJECT_SOURCE_DIR}/core/include")
gtest_discover_tests(epc_law_tests PROPERTIES LABELS "laws" DISCOVERY_TIMEOUT 60)
