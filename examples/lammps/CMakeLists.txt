# epcontact inside LAMMPS (Debian's stock liblammps, no rebuild). GPL-2.0: this folder links LAMMPS, so everything
# built here is covered by LAMMPS's licence; the epcontact library itself does not depend on it.
find_package(LAMMPS QUIET)  # no version: Debian's LAMMPSConfigVersion.cmake accepts only an exact match
find_package(MPI QUIET COMPONENTS CXX)
if(NOT LAMMPS_FOUND OR NOT MPI_CXX_FOUND)
  message(STATUS "examples/lammps: LAMMPS or MPI not found (Debian: lammps liblammps-dev openmpi-bin libopenmpi-dev); skipped")
  return()
endif()

add_library(epcontact_lammps SHARED
  src/law_spec.cpp src/contact_batch.cpp src/pair_epcontact.cpp src/fix_epcontact_history.cpp
  src/fix_epcontact_wall.cpp src/register_styles.cpp)
# The installed LAMMPS headers include fmt/format.h, which Debian does not ship: the shim declares just enough for
# them to parse (see src/lammps_fmt_shim/fmt/format.h for why that is safe).
target_include_directories(epcontact_lammps PRIVATE src/lammps_fmt_shim PUBLIC src)
target_link_libraries(epcontact_lammps PUBLIC LAMMPS::lammps epcontact)
set_target_properties(epcontact_lammps PROPERTIES CXX_VISIBILITY_PRESET hidden)

add_executable(lmp_epcontact src/driver.cpp)
target_include_directories(lmp_epcontact PRIVATE src/lammps_fmt_shim)
target_link_libraries(lmp_epcontact PRIVATE epcontact_lammps)
