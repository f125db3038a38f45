# The C++ laws, their state and the batched kernels. Compiled once, into both libraries.
add_library(epcontact_core OBJECT
  src/error.cpp
  src/law_setup.cpp
  src/laws.cpp
  src/batch.cpp
  src/contact.cpp
  src/impact.cpp
  src/scene.cpp
)
# calibration/ holds the generated table of fitted constants (rathbone_calibration.hpp, from fit_rathbone.py).
target_include_directories(epcontact_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/calibration>)
target_link_libraries(epcontact_core PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json)
# -fno-math-errno: the laws never read errno, and without it every std::sqrt carries a compare-and-call fallback
# into libm that blocks if-conversion of the branch-light kernels (results are unchanged: it only drops errno).
# -Wno-bitwise-instead-of-logical (clang): the validity predicates combine their tests with & on purpose, so that
# the batch's validation pass has no data-dependent branches (batch.hpp).
set(EPC_KERNEL_OPTIONS -fno-math-errno $<$<CXX_COMPILER_ID:Clang>:-Wno-bitwise-instead-of-logical>
    CACHE INTERNAL "compile options of every translation unit that instantiates a law")
target_compile_options(epcontact_core PRIVATE -Wall -Wextra -Wpedantic ${EPC_KERNEL_OPTIONS})
