# epcontact inside LAMMPS (examples/lammps): needs Debian's lammps, liblammps-dev, openmpi-bin, libopenmpi-dev.
if(NOT TARGET lmp_epcontact)
  message(STATUS "tests/lammps: examples/lammps not built (LAMMPS or MPI missing); skipped")
  return()
endif()
find_program(EPC_SYSTEM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(EPC_MPIEXEC NAMES mpirun mpiexec)
find_program(EPC_STOCK_LMP NAMES lmp)

set(_epc_lammps_env
  "EPC_LMP_DRIVER=$<TARGET_FILE:lmp_epcontact>"
  "EPC_LAMMPS_PLUGIN=$<TARGET_FILE:epcontact_lammps>"
  "EPC_LIBRARY=$<TARGET_FILE:epcontact>"
  "EPC_LAMMPS_INPUTS=${PROJECT_SOURCE_DIR}/examples/lammps/inputs"
  "EPC_STOCK_LMP=${EPC_STOCK_LMP}"
  "MPIEXEC=${EPC_MPIEXEC}"
  "OMP_NUM_THREADS=1")
if(TARGET die_compaction)
  list(APPEND _epc_lammps_env "EPC_FORTRAN_DEM=$<TARGET_FILE:die_compaction>")
endif()

# name, test file, ctest PROCESSORS (the MPI test takes both cores so that ctest -j runs nothing beside it)
foreach(_t IN ITEMS "two_spheres:test_two_spheres.py:1" "settle_ranks:test_settle_ranks.py:2"
                    "restart:test_restart.py:1" "inputs:test_bad_input.py:1" "plugin:test_stock_lmp_plugin.py:1"
                    "friction:test_friction.py:1" "outputs:test_outputs.py:2"
                    "die_compaction:test_die_compaction.py:1" "checkpoint:test_checkpoint.py:1"
                    "adhesion:test_adhesion.py:2")
  string(REPLACE ":" ";" _parts ${_t})
  list(GET _parts 0 _name)
  list(GET _parts 1 _file)
  list(GET _parts 2 _procs)
  if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${_file})
    continue()
  endif()
  add_test(NAME lammps.${_name}
    COMMAND ${EPC_SYSTEM_PYTHON} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/${_file}
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(lammps.${_name} PROPERTIES LABELS "lammps;examples" PROCESSORS ${_procs} TIMEOUT 300
    ENVIRONMENT "${_epc_lammps_env}")
endforeach()
