find_package(GTest REQUIRED)
find_package(rapidcheck QUIET)
include(GoogleTest)

# granclock_add_test(NAME SOURCES... [LIBS ...] [LABELS ...]): one GoogleTest executable per unit.
function(granclock_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES} ${T_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main granclock::warnings)
  target_compile_definitions(${name} PRIVATE GRANCLOCK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             GRANCLOCK_EXE="$<TARGET_FILE:granclock>")
  # A list value must reach the generated script with its semicolons escaped.
  string(REPLACE ";" "\\;" labels "unit;${T_LABELS}")
  gtest_discover_tests(${name} PROPERTIES LABELS "${labels}" DISCOVERY_TIMEOUT 60)
endfunction()

# One directory per subsystem, mirroring src/. (A developer may build a subset while working.)
set(GRANCLOCK_TEST_DIRS core flux analysis io cli md sweep CACHE STRING "test directories to build")
foreach(dir IN LISTS GRANCLOCK_TEST_DIRS)
  add_subdirectory(${dir})
endforeach()
