# State that survives versions: checkpoint.txt (written by epc_write_checkpoint from an earlier library, see
# README.md) must load through the public ABI and continue bit for bit. Label "capi".
add_library(epc_checkpoint_io STATIC checkpoint_io.cpp)
target_link_libraries(epc_checkpoint_io PUBLIC epcontact)
target_compile_options(epc_checkpoint_io PRIVATE -Wall -Wextra)

# The writer: built everywhere, run by hand (README.md), never by ctest.
add_executable(epc_write_checkpoint write_checkpoint.cpp)
target_link_libraries(epc_write_checkpoint PRIVATE epc_checkpoint_io epc_scenario)
target_compile_options(epc_write_checkpoint PRIVATE -Wall -Wextra)

add_executable(epc_checkpoint_tests test_checkpoint.cpp)
target_link_libraries(epc_checkpoint_tests PRIVATE epc_checkpoint_io GTest::gtest_main)
target_compile_options(epc_checkpoint_tests PRIVATE -Wall -Wextra)
target_compile_definitions(epc_checkpoint_tests PRIVATE EPC_CHECKPOINT_FILE="${CMAKE_CURRENT_SOURCE_DIR}/checkpoint.txt")
gtest_discover_tests(epc_checkpoint_tests PROPERTIES LABELS "capi" DISCOVERY_TIMEOUT 60)
