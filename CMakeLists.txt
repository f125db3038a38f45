cmake_minimum_required(VERSION 3.25)
project(epcontact VERSION 0.1.0 DESCRIPTION "Contact force laws for elastic-plastic spheres" LANGUAGES C CXX)

# The version lives in one place, the C header; check that project() agrees with it.
file(STRINGS capi/include/epcontact/epcontact.h _epc_version_lines REGEX "#define EPC_(VERSION_(MAJOR|MINOR|PATCH)|ABI_VERSION) ")
foreach(_line IN LISTS _epc_version_lines)
  if(_line MATCHES "#define EPC_([A-Z_]+) ([0-9]+)")
    set(EPC_HEADER_${CMAKE_MATCH_1} ${CMAKE_MATCH_2})
  endif()
endforeach()
if(NOT "${EPC_HEADER_VERSION_MAJOR}.${EPC_HEADER_VERSION_MINOR}.${EPC_HEADER_VERSION_PATCH}" STREQUAL PROJECT_VERSION)
  message(FATAL_ERROR "project version ${PROJECT_VERSION} differs from epcontact.h")
endif()
set(EPC_ABI_VERSION ${EPC_HEADER_ABI_VERSION})

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_C_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)

option(EPC_BUILD_TESTS "Build the tests" ON)
option(EPC_BUILD_CLI "Build the epcontact command-line tool" ON)
option(EPC_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

if(EPC_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

include(GNUInstallDirs)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

add_subdirectory(core)
add_subdirectory(capi)

if(BUILD_TESTING OR EPC_BUILD_TESTS)
  enable_testing()
endif()
if(EPC_BUILD_TESTS)
  add_subdirectory(tests)
endif()
