# Die compaction DEM in legacy-style Fortran (die_compaction) and its C twin (die_compaction_c).
# Works two ways:
#   - inside the epcontact build (examples/CMakeLists.txt adds this folder), against the in-tree targets;
#   - as a downstream project against an INSTALLED epcontact:
#       cmake -S examples/fortran_dem -B build-dem -DCMAKE_PREFIX_PATH=<prefix> && cmake --build build-dem
cmake_minimum_required(VERSION 3.25)
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  project(epcontact_die_compaction LANGUAGES C Fortran)
  if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
  endif()
  find_package(epcontact 0.1 REQUIRED)
  if(NOT TARGET epcontact::epcontact_fortran)
    message(FATAL_ERROR "this epcontact installation has no Fortran module (built with EPC_BUILD_FORTRAN=OFF?)")
  endif()
elseif(NOT TARGET epcontact::epcontact_fortran)
  return() # the Fortran module is not built (EPC_BUILD_FORTRAN=OFF)
endif()

# Both twins must evaluate every expression the same way: no fused multiply-add contraction (on FMA hardware each
# compiler may fuse different products), no fast-math.
set(_epc_dem_flags
  $<$<COMPILE_LANG_AND_ID:Fortran,GNU>:-ffp-contract=off>
  $<$<COMPILE_LANG_AND_ID:C,GNU,Clang>:-ffp-contract=off>
  $<$<COMPILE_LANG_AND_ID:Fortran,Intel,IntelLLVM>:-fp-model=precise>
  $<$<COMPILE_LANG_AND_ID:C,Intel,IntelLLVM>:-fp-model=precise>)

add_executable(die_compaction
  dem_parameters.f90 dem_packing.f90 dem_contacts.f90 dem_integrate.f90 die_compaction.f90)
set_target_properties(die_compaction PROPERTIES Fortran_MODULE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/modules)
target_link_libraries(die_compaction PRIVATE epcontact::epcontact_fortran)
target_compile_options(die_compaction PRIVATE ${_epc_dem_flags})

add_executable(die_compaction_c die_compaction.c)
set_target_properties(die_compaction_c PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON)
target_link_libraries(die_compaction_c PRIVATE epcontact::epcontact m)
target_compile_options(die_compaction_c PRIVATE ${_epc_dem_flags})
