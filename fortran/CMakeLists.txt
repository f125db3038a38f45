# The Fortran interface: libepcontact_fortran.so with the modules
#   epcontact_c   raw bind(C) view of capi/include/epcontact/epcontact.h
#   epcontact     friendly layer (handles with final, optional stat, Fortran strings)
# and the F77-style integer-handle routines EPCF_* (no module needed; constants in epcontact_f77.inc).
# Installed as target epcontact::epcontact_fortran (export set epcontactFortranTargets); the .mod files go to a
# compiler-specific directory, because .mod files are only readable by the compiler (and major version) that
# wrote them: include/epcontact/<compiler>-<major>/, e.g. include/epcontact/gfortran-12/.

# gfortran, ifx, ifort, flang, nvfortran ... : the name a user recognises, plus the major version.
string(TOLOWER "${CMAKE_Fortran_COMPILER_ID}" _epc_fc_id)
if(_epc_fc_id STREQUAL "gnu")
  set(_epc_fc_id gfortran)
elseif(_epc_fc_id STREQUAL "intelllvm")
  set(_epc_fc_id ifx)
elseif(_epc_fc_id STREQUAL "intel")
  set(_epc_fc_id ifort)
elseif(_epc_fc_id MATCHES "flang")
  set(_epc_fc_id flang)
elseif(_epc_fc_id STREQUAL "nvhpc")
  set(_epc_fc_id nvfortran)
endif()
string(REGEX MATCH "^[0-9]+" _epc_fc_major "${CMAKE_Fortran_COMPILER_VERSION}")
set(EPC_FORTRAN_MODULE_INSTALL_DIR "${CMAKE_INSTALL_INCLUDEDIR}/epcontact/${_epc_fc_id}-${_epc_fc_major}")

add_library(epcontact_fortran SHARED src/epcontact_c.f90 src/epcontact.f90 src/epcontact_f77.f90)
add_library(epcontact::epcontact_fortran ALIAS epcontact_fortran)
set_target_properties(epcontact_fortran PROPERTIES
  Fortran_MODULE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/modules
  VERSION ${PROJECT_VERSION}
  SOVERSION ${EPC_ABI_VERSION}
  # Finds libepcontact.so.N next to itself once installed, even if the executable does not link it directly.
  INSTALL_RPATH "$ORIGIN"
  # Where the .mod files are installed (read by tests/fortran for the plain-gfortran build test).
  EPC_MODULE_INSTALL_DIR "${EPC_FORTRAN_MODULE_INSTALL_DIR}")
target_include_directories(epcontact_fortran PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/modules>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/src>   # epcontact_f77.inc
  $<INSTALL_INTERFACE:${EPC_FORTRAN_MODULE_INSTALL_DIR}>)
target_link_libraries(epcontact_fortran PUBLIC epcontact)
if(CMAKE_Fortran_COMPILER_ID STREQUAL "GNU")
  # Standard Fortran 2018 only (bind(C) with optional arguments needs it), and every warning.
  target_compile_options(epcontact_fortran PRIVATE -std=f2018 -Wall -Wextra -pedantic -Wimplicit-interface)
endif()

install(TARGETS epcontact_fortran EXPORT epcontactFortranTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/modules/ DESTINATION ${EPC_FORTRAN_MODULE_INSTALL_DIR}
  FILES_MATCHING PATTERN "*.mod" PATTERN "epcontact_f77_table.mod" EXCLUDE) # the last is internal
install(FILES src/epcontact_f77.inc DESTINATION ${EPC_FORTRAN_MODULE_INSTALL_DIR})
# Included by epcontactConfig.cmake when present (capi/epcontactConfig.cmake.in).
install(EXPORT epcontactFortranTargets NAMESPACE epcontact:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/epcontact)
