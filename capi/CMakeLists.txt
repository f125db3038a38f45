# The stable C ABI: libepcontact.so.<ABI> (only epc_* exported) and libepcontact.a.
set(EPC_CAPI_SOURCES src/constants.cpp src/status.cpp src/law.cpp src/contact.cpp src/batch.cpp src/scene.cpp src/parameters.cpp src/api_table.cpp)

# Compiled once, position-independent, into both libraries, as the core is (epcontact_core): the handle path
# (src/contact.cpp instantiates every law with every effect) is the costliest file of the ABI layer. EPC_API is the
# same visibility attribute for both on ELF; on Windows the static archive then carries dllexport markers, which a
# linker accepts (epcontact_export.h).
add_library(epcontact_capi OBJECT ${EPC_CAPI_SOURCES})
set_target_properties(epcontact_capi PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(epcontact_capi PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}/core/include)
target_link_libraries(epcontact_capi PRIVATE Eigen3::Eigen nlohmann_json::nlohmann_json)
target_compile_options(epcontact_capi PRIVATE -Wall -Wextra -Wpedantic ${EPC_KERNEL_OPTIONS})
target_compile_definitions(epcontact_capi PRIVATE EPC_BUILDING_SHARED)

add_library(epcontact SHARED $<TARGET_OBJECTS:epcontact_capi> $<TARGET_OBJECTS:epcontact_core>)
add_library(epcontact_static STATIC $<TARGET_OBJECTS:epcontact_capi> $<TARGET_OBJECTS:epcontact_core>)
foreach(target epcontact epcontact_static)
  set_target_properties(${target} PROPERTIES LINKER_LANGUAGE CXX)
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
endforeach()
set_target_properties(epcontact PROPERTIES
  VERSION ${PROJECT_VERSION}
  SOVERSION ${EPC_ABI_VERSION}
  LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/epcontact.map)
# Belt and braces with -fvisibility=hidden: the version script exports epc_* and nothing else.
target_link_options(epcontact PRIVATE "LINKER:--version-script=${CMAKE_CURRENT_SOURCE_DIR}/epcontact.map"
                    "LINKER:--no-undefined")
set_target_properties(epcontact_static PROPERTIES OUTPUT_NAME epcontact)
target_compile_definitions(epcontact_static PUBLIC EPC_STATIC)
add_library(epcontact::epcontact ALIAS epcontact)
add_library(epcontact::epcontact_static ALIAS epcontact_static)

if(EPC_BUILD_CLI)
  find_package(CLI11 REQUIRED)
  add_executable(epcontact_cli cli/main.cpp cli/options.cpp cli/compare.cpp cli/parameters.cpp)
  set_target_properties(epcontact_cli PROPERTIES OUTPUT_NAME epcontact)
  target_link_libraries(epcontact_cli PRIVATE epcontact CLI11::CLI11)
  target_compile_options(epcontact_cli PRIVATE -Wall -Wextra)
  # An installed tree runs wherever it is unpacked, without LD_LIBRARY_PATH: the CLI finds libepcontact.so.<ABI>
  # relative to itself ($ORIGIN/../lib for the default layout).
  file(RELATIVE_PATH _epc_bin_to_lib ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR})
  set_target_properties(epcontact_cli PROPERTIES INSTALL_RPATH "$ORIGIN/${_epc_bin_to_lib}")
  install(TARGETS epcontact_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

install(TARGETS epcontact epcontact_static EXPORT epcontactTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES include/epcontact/epcontact.h include/epcontact/epcontact_export.h
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/epcontact)
install(EXPORT epcontactTargets NAMESPACE epcontact:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/epcontact)

include(CMakePackageConfigHelpers)
configure_package_config_file(epcontactConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/epcontactConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/epcontact)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/epcontactConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/epcontactConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/epcontactConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/epcontact)
file(RELATIVE_PATH EPC_PC_PREFIX_FROM_PCFILEDIR /root/${CMAKE_INSTALL_LIBDIR}/pkgconfig /root)
configure_file(epcontact.pc.in ${CMAKE_CURRENT_BINARY_DIR}/epcontact.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/epcontact.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
