# Each example folder with a CMakeLists.txt joins the build.
file(GLOB _epc_example_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
set(EPC_SKIP_EXAMPLE_DIRS "" CACHE STRING "example folders to leave out (names, ;-separated)")
foreach(_dir IN LISTS _epc_example_dirs)
  get_filename_component(_name ${_dir} NAME)
  if(IS_DIRECTORY ${_dir} AND EXISTS ${_dir}/CMakeLists.txt AND NOT _name IN_LIST EPC_SKIP_EXAMPLE_DIRS)
    add_subdirectory(${_dir})
  endif()
endforeach()
