# One small real FEM case (CalculiX) in CI: the elastic range of the reference model (whole hemisphere, centre
# approach, NLGEOM) against Hertz (0.5 %). The full grid is not rerun here: `core/calibration/fem_hemisphere.py`
# regenerates it (many minutes per case).
find_program(EPC_SYSTEM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
add_test(NAME fem.elastic_hertz
  COMMAND ${EPC_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_elastic.py --work-dir ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties(fem.elastic_hertz PROPERTIES LABELS "fem" TIMEOUT 600)
# The pure-Python reference of the fitted law (the kernel logic the C++ law implements) against theory: Hertz
# below yield, C1 at yield, continuity along fine paths, elastic unloading, the identical-sphere mapping.
add_test(NAME fem.reference_law COMMAND ${EPC_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_reference.py)
set_tests_properties(fem.reference_law PROPERTIES LABELS "fem" TIMEOUT 300)
# The resumable driver's step logic (which failing step is held apart) on a hand-made deck and output.
add_test(NAME fem.resumable_steps COMMAND ${EPC_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_resumable.py)
set_tests_properties(fem.resumable_steps PROPERTIES LABELS "fem" TIMEOUT 60)
# rathbone's pair rule: the compiled law against the rule as stated (core/calibration/fit_pair_rule.py's emulation
# on the plain mapping) along every pair FEM, and its constants against the fit of the fit-role pairs.
add_test(NAME fem.pair_rule COMMAND ${EPC_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_pair_rule.py --build ${PROJECT_BINARY_DIR})
set_tests_properties(fem.pair_rule PROPERTIES LABELS "fem" TIMEOUT 300)
