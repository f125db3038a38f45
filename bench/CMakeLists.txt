# Benchmarks (cost of every law and of the effects; the scalar and the vector batch kernel side by side): Google Benchmark binaries over the public C ABI (linked against the shared library,
# as a host links it), and the accuracy-versus-cost report (accuracy_vs_cost.py, README.md in this folder).
# Joins the build from the top-level CMakeLists.txt:
#   option(EPC_BUILD_BENCH "Build the benchmarks (needs Google Benchmark)" ON)
#   if(EPC_BUILD_BENCH AND EXISTS ${PROJECT_SOURCE_DIR}/bench/CMakeLists.txt)
#     add_subdirectory(bench)   # before tests/, whose tests/bench runs these binaries
#   endif()
find_package(benchmark REQUIRED)
find_package(Threads REQUIRED)

add_library(epc_bench_support STATIC
  catalogue.cpp
  history.cpp
  effect_inputs.cpp
  batch_driver.cpp
  bandwidth_bound.cpp
  divider_floor.cpp
  fixtures.cpp
  bench_common.cpp
  options.cpp
)
target_link_libraries(epc_bench_support PUBLIC epcontact benchmark::benchmark)
target_compile_options(epc_bench_support PRIVATE -Wall -Wextra)
# The divider floor is compiled as the library's kernels are (EPC_KERNEL_OPTIONS: no errno branch around sqrt).
set_source_files_properties(divider_floor.cpp PROPERTIES COMPILE_OPTIONS "${EPC_KERNEL_OPTIONS}")

# The plain Hertz loop a user writes inline, as its own compiler vectorises it for this machine: the reference the
# vector benchmark (bench_vector.cpp) puts the library's hertz batch next to. Only this file is built for the host
# CPU; the library itself is built for generic x86-64 and chooses its instruction set at run time.
add_library(epc_bench_plain_hertz STATIC plain_hertz.c)
target_compile_options(epc_bench_plain_hertz PRIVATE -O3 -march=native -fno-math-errno)

foreach(_bench laws effects vector)
  add_executable(epc_bench_${_bench} bench_${_bench}.cpp)
  target_link_libraries(epc_bench_${_bench} PRIVATE epc_bench_support)
  target_compile_options(epc_bench_${_bench} PRIVATE -Wall -Wextra)
endforeach()
target_link_libraries(epc_bench_vector PRIVATE epc_bench_plain_hertz Threads::Threads)

# A deterministic batch run through the C ABI for instruction profiles (callgrind; profile_batch.c says how).
add_executable(epc_profile_batch profile_batch.c)
target_link_libraries(epc_profile_batch PRIVATE epcontact m)
# The same for one contact per call (the handle path; profile_handle.cpp says how).
add_executable(epc_profile_handle profile_handle.cpp)
target_link_libraries(epc_profile_handle PRIVATE epcontact)
