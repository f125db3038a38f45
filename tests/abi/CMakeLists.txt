# The ABI of libepcontact: function table, exported symbols, soname, a C99 -pedantic build of the header, the
# abi-compliance-checker guard against the committed baseline, and the dlopen users of examples/user_subroutine.
# Label `abi` on all; the host runs also carry `examples`. Policy: README.md in this folder.
set(EPC_ABI_HEADER_DIR ${PROJECT_SOURCE_DIR}/capi/include/epcontact)
set(EPC_ABI_HEADER ${EPC_ABI_HEADER_DIR}/epcontact.h)

# ---- the function table, seen from C ------------------------------------------------------------------------------
add_executable(epc_abi_api_table api_table.c)
target_link_libraries(epc_abi_api_table PRIVATE epcontact m)
target_compile_options(epc_abi_api_table PRIVATE -Wall -Wextra)
add_test(NAME abi.api_table COMMAND epc_abi_api_table)
add_test(NAME abi.table_markers COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/table_markers.sh ${EPC_ABI_HEADER})

# ---- exports and soname of the real library -----------------------------------------------------------------------
add_test(NAME abi.exports COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/exports.sh $<TARGET_FILE:epcontact> ${EPC_ABI_HEADER})
add_test(NAME abi.soname COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/soname.sh $<TARGET_FILE:epcontact> ${EPC_ABI_HEADER})

# ---- the header is C99: compiled with exactly these flags, then run ----------------------------------------------
add_executable(epc_abi_c99_header c99_header.c)
target_link_libraries(epc_abi_c99_header PRIVATE epcontact m)
target_compile_options(epc_abi_c99_header PRIVATE -std=c99 -pedantic -Werror -Wall -Wextra)
add_test(NAME abi.c99_header COMMAND epc_abi_c99_header)

# ---- the ABI guard ------------------------------------------------------------------------------------------------
# Not in sanitizer builds: a sanitized library has another register allocation and an ASan runtime that abi-dumper
# cannot load, so its dump would say nothing about the release ABI, which the ordinary build checks; the debug copy
# is then not built at all (it served only these two tests).
if(NOT EPC_SANITIZE)
  # abi-dumper needs DWARF, so the guard dumps a copy of libepcontact.so built from the same sources and options as
  # capi's target, plus -g -Og. With the public headers as system headers and -femit-struct-debug-detailed=sys, full
  # type information is kept only for structs the public header defines: the opaque handles (epc_law, epc_contact)
  # stay opaque in the dump, as they are to every caller, and their private contents never count as ABI.
  # The ABI layer's own sources again (the core's objects carry no public type), with the compile settings of its
  # object library and the link settings of the shared one.
  get_target_property(_epc_sources epcontact_capi SOURCES)
  get_target_property(_epc_source_dir epcontact_capi SOURCE_DIR)
  list(TRANSFORM _epc_sources PREPEND ${_epc_source_dir}/)
  add_library(epcontact_abi_debug SHARED ${_epc_sources} $<TARGET_OBJECTS:epcontact_core>)
  foreach(_property INCLUDE_DIRECTORIES COMPILE_DEFINITIONS COMPILE_OPTIONS LINK_LIBRARIES)
    get_target_property(_value epcontact_capi ${_property})
    if(_value)
      set_property(TARGET epcontact_abi_debug PROPERTY ${_property} "${_value}")
    endif()
  endforeach()
  get_target_property(_value epcontact LINK_OPTIONS)
  set_property(TARGET epcontact_abi_debug PROPERTY LINK_OPTIONS "${_value}")
  target_include_directories(epcontact_abi_debug SYSTEM BEFORE PRIVATE ${_epc_source_dir}/include)
  target_compile_options(epcontact_abi_debug PRIVATE -g -Og -femit-struct-debug-detailed=sys)
  set_target_properties(epcontact_abi_debug PROPERTIES
    OUTPUT_NAME epcontact VERSION ${PROJECT_VERSION} SOVERSION ${EPC_ABI_VERSION}
    LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/abi-debug)

  add_test(NAME abi.compliance
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/abi_check.sh $<TARGET_SONAME_FILE:epcontact_abi_debug> ${EPC_ABI_HEADER_DIR}
            ${CMAKE_CURRENT_SOURCE_DIR}/baseline ${CMAKE_CURRENT_BINARY_DIR}/compliance)
  add_test(NAME abi.compliance_detects_breaks
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/abi_guard_selftest.sh
            ${CMAKE_CURRENT_SOURCE_DIR}/baseline/epcontact-abi${EPC_ABI_VERSION}.dump
            ${CMAKE_CURRENT_BINARY_DIR}/compliance_selftest)
  # (the checker compiles the header twice: 40–160 s on a loaded 2-core machine)
  set_tests_properties(abi.compliance abi.compliance_detects_breaks PROPERTIES LABELS "abi" TIMEOUT 400)
endif()

# ---- the hand-written mirrors of the header (ctypes in tests/python and bench, the dlopen Fortran module) ----------
add_test(NAME abi.mirrors COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_mirrors.py ${PROJECT_SOURCE_DIR}
         $<TARGET_FILE:epcontact>)
set_tests_properties(abi.api_table abi.table_markers abi.exports abi.soname abi.c99_header abi.mirrors
                     PROPERTIES LABELS "abi" TIMEOUT 120)
# Label python too: it loads the library into the (uninstrumented) interpreter through ctypes, which a sanitized
# library refuses, so the sanitizer step leaves it out with the other python tests.
set_tests_properties(abi.mirrors PROPERTIES LABELS "abi;python")

# ---- dlopen users: examples/user_subroutine -----------------------------------------------------------------------
if(NOT TARGET epc_usub_host)
  return()
endif()
set(_host $<TARGET_FILE:epc_usub_host>)
set(_library "EPCONTACT_LIBRARY=$<TARGET_SONAME_FILE:epcontact>")
set(_expect ${CMAKE_CURRENT_SOURCE_DIR}/expect_failure.sh)
set(_runs ${CMAKE_CURRENT_BINARY_DIR}/host_runs)
file(MAKE_DIRECTORY ${_runs})

# The direct-call reference: the same scene, epc_batch_update linked, plus closed-form physics checks.
add_executable(epc_linked_reference linked_reference.c)
target_link_libraries(epc_linked_reference PRIVATE epc_explicit_solver epcontact m)
set_target_properties(epc_linked_reference PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(epc_linked_reference PRIVATE -Wall -Wextra -Wpedantic)

math(EXPR _next_abi "${EPC_ABI_VERSION} + 1")
# Test-only subroutines that ask for the next ABI: a subroutine compiled for a newer library than the one installed.
epc_add_user_contact_c(user_contact_c_next_abi "(EPC_ABI_VERSION+1)")
set(_languages c)
if(TARGET user_contact_fortran)
  # examples/user_subroutine enabled Fortran in its own scope; targets here need it in this one too.
  if(NOT CMAKE_Fortran_COMPILER_LOADED)
    enable_language(Fortran)
  endif()
  epc_add_user_contact_fortran(user_contact_fortran_next_abi "(EPC_ABI_VERSION_NUMBER+1)")
  list(APPEND _languages fortran)
  add_executable(epc_abi_fortran_mirror_layout fortran_mirror_layout.c fortran_mirror_layout.f90)
  target_link_libraries(epc_abi_fortran_mirror_layout PRIVATE epc_fortran_dl)
  target_include_directories(epc_abi_fortran_mirror_layout PRIVATE ${PROJECT_SOURCE_DIR}/capi/include)
  set_target_properties(epc_abi_fortran_mirror_layout PROPERTIES LINKER_LANGUAGE Fortran
                        Fortran_MODULE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/mirror_layout_modules)
  add_test(NAME user_subroutine.fortran.mirror_layout COMMAND epc_abi_fortran_mirror_layout)
  set_tests_properties(user_subroutine.fortran.mirror_layout PROPERTIES LABELS "abi;examples")
endif()

set(_no_link_files ${_host})
foreach(_language IN LISTS _languages)
  set(_sub $<TARGET_FILE:user_contact_${_language}>)
  set(_t user_subroutine.${_language})
  list(APPEND _no_link_files ${_sub})

  # The analysis, with one thread and with two threads calling the subroutine at once on separate blocks.
  add_test(NAME ${_t}.run COMMAND env ${_library} ${_host} --subroutine ${_sub} --output ${_runs}/${_language}_1.txt)
  add_test(NAME ${_t}.run_two_threads
    COMMAND env ${_library} ${_host} --subroutine ${_sub} --threads 2 --output ${_runs}/${_language}_2.txt)
  set_tests_properties(${_t}.run PROPERTIES FIXTURES_SETUP usub_${_language}_1)
  set_tests_properties(${_t}.run_two_threads PROPERTIES FIXTURES_SETUP usub_${_language}_2)
  # Bit for bit: the dlopen path against epc_batch_update linked directly; two threads against one.
  add_test(NAME ${_t}.equals_linked_call
    COMMAND epc_linked_reference --compare ${_runs}/${_language}_1.txt)
  set_tests_properties(${_t}.equals_linked_call PROPERTIES FIXTURES_REQUIRED usub_${_language}_1)
  add_test(NAME ${_t}.two_threads_equal_one
    COMMAND ${CMAKE_COMMAND} -E compare_files ${_runs}/${_language}_1.txt ${_runs}/${_language}_2.txt)
  set_tests_properties(${_t}.two_threads_equal_one
    PROPERTIES FIXTURES_REQUIRED "usub_${_language}_1;usub_${_language}_2")

  # Every failure is the subroutine's message, then the host's clean stop with exit status 2 (no crash).
  set(_stopped "host: the user subroutine raised error flag")
  add_test(NAME ${_t}.error.library_variable_unset
    COMMAND ${_expect} 2 "EPCONTACT_LIBRARY is not set" ${_stopped} --
            env -u EPCONTACT_LIBRARY ${_host} --subroutine ${_sub} --threads 2)
  add_test(NAME ${_t}.error.library_missing
    COMMAND ${_expect} 2 "cannot load EPCONTACT_LIBRARY=.*No such file" ${_stopped} --
            env EPCONTACT_LIBRARY=${_runs}/no/such/libepcontact.so.1 ${_host} --subroutine ${_sub})
  add_test(NAME ${_t}.error.not_a_library
    COMMAND ${_expect} 2 "cannot load EPCONTACT_LIBRARY=.*epcontact.h.*(invalid ELF header|file too short)"
            ${_stopped} -- env EPCONTACT_LIBRARY=${EPC_ABI_HEADER} ${_host} --subroutine ${_sub})
  add_test(NAME ${_t}.error.not_epcontact
    COMMAND ${_expect} 2 "has no symbol epc_get_api: it is not an epcontact library" ${_stopped} --
            env EPCONTACT_LIBRARY=${_sub} ${_host} --subroutine ${_sub})
  add_test(NAME ${_t}.error.abi_mismatch
    COMMAND ${_expect} 2 "cannot serve ABI ${_next_abi} .*EPC_ERR_ABI_VERSION" ${_stopped} --
            env ${_library} ${_host} --subroutine $<TARGET_FILE:user_contact_${_language}_next_abi>)
  add_test(NAME ${_t}.error.too_few_state_variables
    COMMAND ${_expect} 2 "needs 2 state variables per contact, the solver provides nstate = 1" ${_stopped} --
            env ${_library} ${_host} --subroutine ${_sub} --nstate 1)
  foreach(_case run run_two_threads equals_linked_call two_threads_equal_one error.library_variable_unset
                error.library_missing error.not_a_library error.not_epcontact error.abi_mismatch
                error.too_few_state_variables)
    set_tests_properties(${_t}.${_case} PROPERTIES LABELS "abi;examples" TIMEOUT 120)
  endforeach()
endforeach()

add_test(NAME user_subroutine.no_link_dependency
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/no_link_dependency.sh ${_no_link_files})
set_tests_properties(user_subroutine.no_link_dependency PROPERTIES LABELS "abi;examples")
