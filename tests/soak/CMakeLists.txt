# The soak run (tests/soak/soak.sh): built in every build, never run by ctest (it runs for hours at full size).
add_executable(epc_soak soak.cpp)
target_link_libraries(epc_soak PRIVATE epcontact)
target_compile_options(epc_soak PRIVATE -Wall -Wextra)
