find_program(EPC_SYSTEM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
add_test(NAME cli.commands
  COMMAND ${EPC_SYSTEM_PYTHON} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_cli.py)
set_tests_properties(cli.commands PROPERTIES LABELS "cli"
  ENVIRONMENT "EPCONTACT_CLI=$<TARGET_FILE:epcontact_cli>;EPC_FEM_DATA=${PROJECT_SOURCE_DIR}/core/calibration/fem_data")
