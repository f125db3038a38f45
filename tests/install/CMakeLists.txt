# Installs the build tree into a scratch prefix and builds two tiny downstream programs against the installed
# tree: one with CMake find_package(epcontact), one with pkg-config. Both must compute Hertz correctly.
add_test(NAME install.downstream
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${CMAKE_BINARY_DIR}
    -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/downstream
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
    -DC_COMPILER=${CMAKE_C_COMPILER}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/check_install.cmake)
set_tests_properties(install.downstream PROPERTIES LABELS "install" TIMEOUT 600)
