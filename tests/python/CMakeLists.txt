# The Python module's tests (pytest, python3-pytest): run from the build tree's package, against
# the granclock program of the same build. Label e2e: they run whole MD and flux runs, so the
# sanitized pass (scripts/sanitize) leaves them out, as it does the other end-to-end tests.
add_test(NAME test_python COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(test_python PROPERTIES LABELS "python;e2e" TIMEOUT 900
                     ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;GRANCLOCK_EXE=$<TARGET_FILE:granclock>")
