# Tests: GoogleTest for C++, plain C for the ABI, and one folder per area (each with its own CMakeLists.txt).
# Labels: every test carries at least one of core, capi, cli, install, fortran, python, abi, fem, peer.
find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB _epc_test_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(_dir IN LISTS _epc_test_dirs)
  if(IS_DIRECTORY ${_dir} AND EXISTS ${_dir}/CMakeLists.txt)
    add_subdirectory(${_dir})
  endif()
endforeach()
