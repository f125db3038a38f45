# Tests: GoogleTest for C++, plain C for the ABI, and one folder per area (each with its own CMakeLists.txt).
# Labels: every test carries at least one of core, capi, cli, install, effects, laws, stress, fortran, python, abi,
# examples, fem, peer, bench, lammps, fuzz.
find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB _epc_test_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
set(EPC_SKIP_TEST_DIRS "" CACHE STRING "test folders to leave out (names, ;-separated), for partial local builds")
foreach(_dir IN LISTS _epc_test_dirs)
  get_filename_component(_name ${_dir} NAME)
  if(IS_DIRECTORY ${_dir} AND EXISTS ${_dir}/CMakeLists.txt AND NOT _name IN_LIST EPC_SKIP_TEST_DIRS)
    add_subdirectory(${_dir})
  endif()
endforeach()
