# Shared set-up of the hot-path tests (tests/threads, tests/alloc, tests/checkpoint): laws of every effect
# combination and deterministic contact paths, over the public C header.
add_library(epc_scenario STATIC scenario.cpp)
target_include_directories(epc_scenario PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(epc_scenario PUBLIC epcontact)
target_compile_options(epc_scenario PRIVATE -Wall -Wextra)
