# The Python module's tests (pytest, python3-pytest): run from the build tree's package, against
# the granclock program of the same build.
set(_python_test_env "PYTHONPATH=${CMAKE_BINARY_DIR}/python" "GRANCLOCK_EXE=$<TARGET_FILE:granclock>")
if(GRANCLOCK_SANITIZE)
  # The sanitized extension needs its runtimes loaded before the interpreter starts; the
  # interpreter's own allocations are not ours to check for leaks.
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so OUTPUT_VARIABLE _asan OUTPUT_STRIP_TRAILING_WHITESPACE)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libubsan.so OUTPUT_VARIABLE _ubsan OUTPUT_STRIP_TRAILING_WHITESPACE)
  list(APPEND _python_test_env "LD_PRELOAD=${_asan}:${_ubsan}" "ASAN_OPTIONS=detect_leaks=0")
endif()
add_test(NAME test_python COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(test_python PROPERTIES LABELS "python;e2e" TIMEOUT 900 ENVIRONMENT "${_python_test_env}")
