# No allocation in the hot path: malloc interposed in the test executable counts every allocation during the batch
# and handle updates of every law and effect combination. Label "stress". Not in sanitizer builds: ASan (and
# valgrind, which does not run this label) replace malloc themselves.
if(EPC_SANITIZE)
  return()
endif()
add_executable(epc_no_allocation_tests test_no_allocation.cpp)
target_link_libraries(epc_no_allocation_tests PRIVATE epc_scenario GTest::gtest_main)
target_compile_options(epc_no_allocation_tests PRIVATE -Wall -Wextra)
gtest_discover_tests(epc_no_allocation_tests PROPERTIES LABELS "stress" DISCOVERY_TIMEOUT 60)
