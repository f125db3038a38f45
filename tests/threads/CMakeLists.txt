# The thread rules of epcontact.h ("Threads") under many threads at once, over the public C header. Label "stress"
# (not "capi": valgrind, which serialises threads, would spend minutes on them; the ASan step checks their memory);
# tests/sanitize.sh tsan builds only this folder (and tests/support) under ThreadSanitizer and runs it there too.
find_package(Threads REQUIRED)
add_executable(epc_thread_tests test_threads.cpp)
target_link_libraries(epc_thread_tests PRIVATE epc_scenario GTest::gtest_main Threads::Threads)
target_compile_options(epc_thread_tests PRIVATE -Wall -Wextra)
gtest_discover_tests(epc_thread_tests PROPERTIES LABELS "stress" DISCOVERY_TIMEOUT 60)

# Under ThreadSanitizer (tests/sanitize.sh tsan sets EPC_TSAN_PYTHON=ON) the Python extension is built here as well,
# from python/ext against the instrumented shared library (the wheel links the static one; the code is the same, and
# this build compiles the C API once), and python_threads.py runs it in Debian's interpreter
# with the TSan runtime preloaded (the interpreter itself is not instrumented; TSan intercepts its locks, the GIL).
option(EPC_TSAN_PYTHON "Build the Python extension into this folder and run python_threads.py (TSan builds)" OFF)
if(EPC_TSAN_PYTHON)
  find_package(Python3 COMPONENTS Interpreter Development.Module REQUIRED)
  find_package(pybind11 CONFIG REQUIRED)
  file(GLOB _epc_ext_sources ${PROJECT_SOURCE_DIR}/python/ext/*.cpp)
  set(_epc_package ${CMAKE_CURRENT_BINARY_DIR}/python/epcontact)
  pybind11_add_module(epc_tsan_python_core MODULE ${_epc_ext_sources})
  set_target_properties(epc_tsan_python_core PROPERTIES OUTPUT_NAME _core LIBRARY_OUTPUT_DIRECTORY ${_epc_package})
  target_link_libraries(epc_tsan_python_core PRIVATE epcontact)
  file(GLOB _epc_package_files ${PROJECT_SOURCE_DIR}/python/src/epcontact/*.py)
  file(COPY ${_epc_package_files} DESTINATION ${_epc_package})
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libtsan.so.2
                  OUTPUT_VARIABLE _epc_tsan_runtime OUTPUT_STRIP_TRAILING_WHITESPACE)
  add_test(NAME threads.python COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python_threads.py)
  set_tests_properties(threads.python PROPERTIES LABELS "python"
    ENVIRONMENT "LD_PRELOAD=${_epc_tsan_runtime};PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR}/python"
    PASS_REGULAR_EXPRESSION "python_threads: 0 differences")
endif()
