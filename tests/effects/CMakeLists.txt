add_executable(epc_effects_tests test_damping.cpp test_tangential.cpp test_rolling.cpp test_effect_state.cpp
  ${PROJECT_SOURCE_DIR}/tests/core/reference.cpp)
target_include_directories(epc_effects_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/core)
target_link_libraries(epc_effects_tests PRIVATE epcontact GTest::gtest_main)
gtest_discover_tests(epc_effects_tests PROPERTIES LABELS "effects" DISCOVERY_TIMEOUT 60)
