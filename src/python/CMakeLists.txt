# The Python module `granclock` (docs/PYTHON.md): the package granclock/ (pure Python) around the
# extension granclock._core (pybind11), both placed in ${CMAKE_BINARY_DIR}/python, so that
# PYTHONPATH=build/release/python python3 -c "import granclock" works from the build tree.
pybind11_add_module(granclock_python MODULE Module.cpp)
target_link_libraries(granclock_python PRIVATE granclock::io granclock::warnings)
set_target_properties(granclock_python PROPERTIES OUTPUT_NAME _core LIBRARY_OUTPUT_DIRECTORY
                                                  ${CMAKE_BINARY_DIR}/python/granclock)
# The package's Python file, copied next to the extension whenever it changes.
set(_package_init ${CMAKE_BINARY_DIR}/python/granclock/__init__.py)
add_custom_command(
  OUTPUT ${_package_init}
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/granclock/__init__.py ${_package_init}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/granclock/__init__.py)
add_custom_target(granclock_python_package ALL DEPENDS ${_package_init})
add_dependencies(granclock_python granclock_python_package)
