# DEM validation of the rathbone law: repeated impacts of two identical spheres on one contact and the sphere-wall
# restitution curve, against held-out FEM energies, the DEM's own energy balance and Thornton's closed form; head-on
# impacts of two deformable spheres against every pair FEM of core/calibration/fem_pairs (test_dem_pairs.cpp).
# fem_csv: the FEM CSV reader the law tests use too.
add_executable(epc_dem_tests dem_support.cpp test_dem_impacts.cpp test_dem_pairs.cpp ${PROJECT_SOURCE_DIR}/tests/laws/fem_csv.cpp)
target_include_directories(epc_dem_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/laws)
target_link_libraries(epc_dem_tests PRIVATE epcontact GTest::gtest_main)
target_compile_options(epc_dem_tests PRIVATE -Wall -Wextra)
target_compile_definitions(epc_dem_tests PRIVATE EPC_FEM_DATA_DIR="${PROJECT_SOURCE_DIR}/core/calibration/fem_data"
                                                  EPC_FEM_HEMISPHERE_DIR="${PROJECT_SOURCE_DIR}/core/calibration/fem_hemisphere"
                                                  EPC_FEM_PAIRS_DIR="${PROJECT_SOURCE_DIR}/core/calibration/fem_pairs")
if(TARGET epcontact_cli)
  target_compile_definitions(epc_dem_tests PRIVATE EPC_CLI_PATH="$<TARGET_FILE:epcontact_cli>")
  add_dependencies(epc_dem_tests epcontact_cli)
else()
  target_compile_definitions(epc_dem_tests PRIVATE EPC_CLI_PATH="")
endif()
# Two labels: gtest_discover_tests(... PROPERTIES LABELS "laws;dem") loses the second one (CMake 3.25 writes
# "LABELS laws dem", i.e. a property named dem; see tests/stress/CMakeLists.txt), so the tests are registered at
# configure time from the TEST() macros of the source, which keeps the list intact.
gtest_add_tests(TARGET epc_dem_tests SOURCES test_dem_impacts.cpp test_dem_pairs.cpp TEST_LIST _epc_dem_tests)
set_tests_properties(${_epc_dem_tests} PROPERTIES LABELS "laws;dem" TIMEOUT 120 SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
