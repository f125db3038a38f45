# One small real FEM case (CalculiX) in CI: the elastic range of the sphere-on-flat model against Hertz (1%).
# The full calibration grid is not rerun here: `core/calibration/fem_grid.py` regenerates it (minutes per case).
find_program(EPC_SYSTEM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
add_test(NAME fem.elastic_hertz
  COMMAND ${EPC_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_elastic.py --work-dir ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties(fem.elastic_hertz PROPERTIES LABELS "fem" TIMEOUT 600)
