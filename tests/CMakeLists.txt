find_package(GTest REQUIRED)
find_package(rapidcheck REQUIRED)  # property tests; librapidcheck-dev (scripts/install-deps)

# granclock_add_test(NAME SOURCES... [LIBS ...] [LABELS ...]): one GoogleTest executable per unit,
# registered as one CTest test carrying the labels "unit" and LABELS (select with ctest -L).
function(granclock_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES} ${T_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main granclock::warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE GRANCLOCK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             GRANCLOCK_EXE="$<TARGET_FILE:granclock>")
  # One CTest test per unit (test executable): labels are then plain test properties.
  add_test(NAME ${name} COMMAND ${name} --gtest_color=no)
  set_tests_properties(${name} PROPERTIES LABELS "unit;${T_LABELS}" TIMEOUT 1800)
endfunction()

# One directory per subsystem, mirroring src/. (A developer may build a subset while working.)
set(GRANCLOCK_TEST_DIRS core flux analysis io cli md sweep render report CACHE STRING "test directories to build")
foreach(dir IN LISTS GRANCLOCK_TEST_DIRS)
  add_subdirectory(${dir})
endforeach()
if(GRANCLOCK_PYTHON)
  add_subdirectory(python)
endif()
