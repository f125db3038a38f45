# examples/fortran_dem as a downstream project: find_package(epcontact) against the INSTALLED prefix only, build,
# run, and compare its punch curve with the in-tree build's (same compiler: identical bit for bit).
# Usage: cmake -DSOURCE=examples/fortran_dem -DWORK=... -DPREFIX=... -DFortran_COMPILER=... -DC_COMPILER=...
#              -DCOMPARE=compare_curves -DREFERENCE=in-tree.csv -P downstream_cmake.cmake
file(REMOVE_RECURSE "${WORK}")
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message(STATUS "${out}")
  if(NOT result EQUAL 0)
    message(FATAL_ERROR "failed (${result}): ${ARGN}\n${err}")
  endif()
endfunction()
# CMAKE_FIND_USE_PACKAGE_REGISTRY=OFF and the explicit prefix keep the build tree out of the search.
run("${CMAKE_COMMAND}" -S "${SOURCE}" -B "${WORK}" -DCMAKE_PREFIX_PATH=${PREFIX}
    -DCMAKE_Fortran_COMPILER=${Fortran_COMPILER} -DCMAKE_C_COMPILER=${C_COMPILER}
    -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF -DCMAKE_BUILD_TYPE=Release)
file(STRINGS "${WORK}/CMakeCache.txt" found REGEX "^epcontact_DIR:")
string(FIND "${found}" "${PREFIX}" at)
if(NOT at GREATER -1)
  message(FATAL_ERROR "find_package(epcontact) did not use the installed prefix: ${found}")
endif()
message(STATUS "found the installed package: ${found}")
run("${CMAKE_COMMAND}" --build "${WORK}")
run("${WORK}/die_compaction" "${WORK}/punch_curve.csv")
run("${COMPARE}" same "${WORK}/punch_curve.csv" "${REFERENCE}")
