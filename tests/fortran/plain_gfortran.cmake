# The plain command line of examples/fortran_dem/README.md, against the INSTALLED library:
#   gfortran -O2 -ffp-contract=off -I$PREFIX/include/epcontact/gfortran-N <sources> \
#            -L$PREFIX/lib -lepcontact_fortran -lepcontact -Wl,-rpath,$PREFIX/lib -o die_compaction
# then runs it and compares its curve with the C twin's (bit for bit).
# Usage: cmake -DSOURCE=... -DWORK=... -DPREFIX=... -DMODULE_DIR=include/epcontact/gfortran-12 -DLIB_DIR=lib
#              -DFortran_COMPILER=gfortran -DCOMPARE=... -DREFERENCE=c.csv -P plain_gfortran.cmake
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
set(sources dem_parameters.f90 dem_packing.f90 dem_contacts.f90 dem_integrate.f90 die_compaction.f90)
list(TRANSFORM sources PREPEND "${SOURCE}/")
set(command "${Fortran_COMPILER}" -O2 -ffp-contract=off "-I${PREFIX}/${MODULE_DIR}" ${sources}
    "-L${PREFIX}/${LIB_DIR}" -lepcontact_fortran -lepcontact "-Wl,-rpath,${PREFIX}/${LIB_DIR}" -o die_compaction)
string(REPLACE ";" " " shown "${command}")
message(STATUS "${shown}")
execute_process(COMMAND ${command} WORKING_DIRECTORY "${WORK}" RESULT_VARIABLE result ERROR_VARIABLE err)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "the plain gfortran build failed:\n${err}")
endif()
execute_process(COMMAND "${WORK}/die_compaction" "${WORK}/punch_curve.csv" RESULT_VARIABLE result
                OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "${out}")
if(NOT result EQUAL 0)
  message(FATAL_ERROR "die_compaction failed:\n${err}")
endif()
execute_process(COMMAND "${COMPARE}" same "${WORK}/punch_curve.csv" "${REFERENCE}" RESULT_VARIABLE result
                OUTPUT_VARIABLE out)
message(STATUS "${out}")
if(NOT result EQUAL 0)
  message(FATAL_ERROR "the plain-gfortran curve differs from the C twin's")
endif()
