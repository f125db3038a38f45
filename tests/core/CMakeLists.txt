# Physics and C ABI behaviour of the laws, through the public C header (what every host sees).
add_executable(epc_core_tests
  reference.cpp
  test_hertz.cpp
  test_thornton.cpp
  test_impact.cpp
  test_batch.cpp
  test_bad_input.cpp
)
target_link_libraries(epc_core_tests PRIVATE epcontact GTest::gtest_main)
target_compile_options(epc_core_tests PRIVATE -Wall -Wextra)
gtest_discover_tests(epc_core_tests PROPERTIES LABELS core DISCOVERY_TIMEOUT 60)
# They test the C ABI as much as the core: label every test of this folder capi too.
set_property(DIRECTORY APPEND PROPERTY LABELS capi)

# A law defined only in a test, run through the core's generic parts (dispatch, composite, state rules, batch
# kernel): what adding a law takes. Links the core's objects directly, as it uses C++ types.
add_executable(epc_law_registry_tests test_law_registry.cpp)
target_link_libraries(epc_law_registry_tests PRIVATE epcontact_core GTest::gtest_main)
target_compile_options(epc_law_registry_tests PRIVATE -Wall -Wextra ${EPC_KERNEL_OPTIONS})
gtest_discover_tests(epc_law_registry_tests PROPERTIES LABELS core DISCOVERY_TIMEOUT 60)

# The adhesion effect's inlined cube root against libm's, bit for bit (C++: it is not in the C ABI).
add_executable(epc_adhesion_cbrt_tests test_adhesion_cbrt.cpp)
target_link_libraries(epc_adhesion_cbrt_tests PRIVATE epcontact_core GTest::gtest_main)
target_compile_options(epc_adhesion_cbrt_tests PRIVATE -Wall -Wextra ${EPC_KERNEL_OPTIONS})
gtest_discover_tests(epc_adhesion_cbrt_tests PROPERTIES LABELS "core;effects" DISCOVERY_TIMEOUT 60)

# The lane-generic exp, expm1, log and pow (kernels/lane_math.hpp) against long double (C++: not in the C ABI).
add_executable(epc_lane_math_tests test_lane_math.cpp)
target_link_libraries(epc_lane_math_tests PRIVATE epcontact_core GTest::gtest_main)
target_compile_options(epc_lane_math_tests PRIVATE -Wall -Wextra ${EPC_KERNEL_OPTIONS})
gtest_discover_tests(epc_lane_math_tests PROPERTIES LABELS "core;vector" DISCOVERY_TIMEOUT 60)
