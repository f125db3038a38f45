# Installs the whole epcontact build into a fresh prefix (the fixture of the downstream Fortran tests).
# Usage: cmake -DBUILD_DIR=... -DPREFIX=... -P install_prefix.cmake
file(REMOVE_RECURSE "${PREFIX}")
execute_process(COMMAND "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${PREFIX}" RESULT_VARIABLE result
                OUTPUT_QUIET)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "cmake --install ${BUILD_DIR} --prefix ${PREFIX} failed: ${result}")
endif()
message(STATUS "installed into ${PREFIX}")
