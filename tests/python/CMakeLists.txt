# Python binding (python/): build the wheel, install it into a fresh venv in the build tree, and run the pytest
# suite against the installed package from outside the source tree (run_wheel_tests.py says how).
# The wheel links this build's libepcontact.a; the tests use this build's libepcontact.so (through ctypes) and
# its `epcontact` binary as independent references.

if(EPC_SANITIZE)
  # libepcontact.a is instrumented in sanitizer builds, and an uninstrumented python cannot load it.
  message(STATUS "python: tests skipped in a sanitizer build")
  return()
endif()

# Debian's interpreter: it has numpy, pytest, hypothesis, matplotlib and pybind11 (see .ci/install-deps.sh).
set(EPC_PYTHON /usr/bin/python3 CACHE FILEPATH "Python used to build and test the epcontact wheel")
if(NOT EXISTS ${EPC_PYTHON})
  find_package(Python3 COMPONENTS Interpreter REQUIRED)
  set(EPC_PYTHON ${Python3_EXECUTABLE})
endif()

set(_epc_python_cli_args)
if(TARGET epcontact_cli)
  set(_epc_python_cli_args --cli $<TARGET_FILE:epcontact_cli>)
endif()
add_test(NAME python_wheel
  COMMAND ${EPC_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/run_wheel_tests.py
          --source-root ${PROJECT_SOURCE_DIR}
          --work-dir ${CMAKE_CURRENT_BINARY_DIR}/wheel-test
          --static-library $<TARGET_FILE:epcontact_static>
          --c-library $<TARGET_FILE:epcontact>
          ${_epc_python_cli_args}
          -- -q)
set_tests_properties(python_wheel PROPERTIES LABELS python TIMEOUT 1200 ENVIRONMENT "EPC_BUILD_JOBS=2")

# The C++ side of the benchmark python/benchmarks/bench_batch.py (not a test: run it by hand, see python/README.md).
add_executable(epc_bench_batch ${PROJECT_SOURCE_DIR}/python/benchmarks/bench_batch.cpp)
target_link_libraries(epc_bench_batch PRIVATE epcontact)
target_compile_options(epc_bench_batch PRIVATE -Wall -Wextra)
