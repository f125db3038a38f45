# A stand-in commercial explicit solver (epc_usub_host) and user subroutines in C and Fortran that reach epcontact
# only through dlopen(EPCONTACT_LIBRARY) + epc_get_api: neither the host nor the subroutines link epcontact.
# tests/abi runs them (labels abi, examples) and builds the test-only variants with the functions below.
find_package(Threads REQUIRED)

# The solver's time loop; also linked into the direct-call reference of tests/abi.
add_library(epc_explicit_solver STATIC explicit_solver.c)
target_include_directories(epc_explicit_solver PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(epc_explicit_solver PUBLIC Threads::Threads m)
set_target_properties(epc_explicit_solver PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(epc_explicit_solver PRIVATE -Wall -Wextra -Wpedantic)

add_executable(epc_usub_host host.c)
target_link_libraries(epc_usub_host PRIVATE epc_explicit_solver ${CMAKE_DL_LIBS})
set_target_properties(epc_usub_host PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(epc_usub_host PRIVATE -Wall -Wextra -Wpedantic)

# A user subroutine in C, as a MODULE library (dlopen'ed by the solver, no soname) exporting only `vucontact`.
# `abi` is the ABI version it asks epc_get_api for. It sees the epcontact header only, for types and constants.
function(epc_add_user_contact_c name abi)
  set(dir ${CMAKE_CURRENT_FUNCTION_LIST_DIR})
  add_library(${name} MODULE ${dir}/user_contact.c)
  target_include_directories(${name} PRIVATE ${dir} ${PROJECT_SOURCE_DIR}/capi/include)
  target_compile_definitions(${name} PRIVATE "USER_CONTACT_ABI=${abi}")
  target_link_libraries(${name} PRIVATE Threads::Threads ${CMAKE_DL_LIBS})
  target_compile_options(${name} PRIVATE -Wall -Wextra -Wpedantic)
  target_link_options(${name} PRIVATE "LINKER:--version-script=${dir}/user_contact.map" "LINKER:--no-undefined")
  set_target_properties(${name} PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF
                                           LINK_DEPENDS ${dir}/user_contact.map)
endfunction()
epc_add_user_contact_c(user_contact_c EPC_ABI_VERSION)

# The Fortran user subroutine needs gfortran: enabled at the top level when fortran/ exists, else here.
if(NOT DEFINED EPC_BUILD_FORTRAN OR EPC_BUILD_FORTRAN)
  if(NOT CMAKE_Fortran_COMPILER_LOADED)
    include(CheckLanguage)
    check_language(Fortran)
    if(CMAKE_Fortran_COMPILER)
      enable_language(Fortran)
    endif()
  endif()
endif()
set(EPC_USER_CONTACT_FORTRAN ${CMAKE_Fortran_COMPILER_LOADED} CACHE INTERNAL "Fortran user subroutine built")

if(EPC_USER_CONTACT_FORTRAN)
  # -frecursive keeps gfortran's locals on the stack: the solver calls the subroutine from several threads.
  set(EPC_USER_CONTACT_FORTRAN_FLAGS -frecursive -Wall -Wextra -Wno-compare-reals)
  add_library(epc_fortran_dl OBJECT epcontact_dl.f90 posix_dl.f90)
  set_target_properties(epc_fortran_dl PROPERTIES POSITION_INDEPENDENT_CODE ON
                                                  Fortran_MODULE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/fortran_dl)
  target_include_directories(epc_fortran_dl PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/fortran_dl)
  target_compile_options(epc_fortran_dl PRIVATE ${EPC_USER_CONTACT_FORTRAN_FLAGS})

  # A user subroutine in Fortran, the same contract as the C one. Each copy keeps its own .mod directory.
  function(epc_add_user_contact_fortran name abi)
    set(dir ${CMAKE_CURRENT_FUNCTION_LIST_DIR})
    add_library(${name} MODULE ${dir}/user_contact.F90)
    target_link_libraries(${name} PRIVATE epc_fortran_dl Threads::Threads ${CMAKE_DL_LIBS})
    target_compile_definitions(${name} PRIVATE "USER_CONTACT_ABI=${abi}")
    target_compile_options(${name} PRIVATE ${EPC_USER_CONTACT_FORTRAN_FLAGS})
    target_link_options(${name} PRIVATE "LINKER:--version-script=${dir}/user_contact.map" "LINKER:--no-undefined")
    set_target_properties(${name} PROPERTIES Fortran_MODULE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/${name}_modules
                                             LINK_DEPENDS ${dir}/user_contact.map)
  endfunction()
  epc_add_user_contact_fortran(user_contact_fortran EPC_ABI_VERSION_NUMBER)
endif()
