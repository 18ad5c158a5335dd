# The version text (git describe), regenerated at every build; the file changes only with the commit.
set(GRANCLOCK_VERSION_CPP ${CMAKE_CURRENT_BINARY_DIR}/Version.cpp)
add_custom_target(granclock_version_text
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${GRANCLOCK_VERSION_CPP} -DVERSION=${PROJECT_VERSION}
          -P ${PROJECT_SOURCE_DIR}/cmake/GitDescribe.cmake
  BYPRODUCTS ${GRANCLOCK_VERSION_CPP}
  COMMENT "granclock version from git describe")

add_library(granclock_app STATIC
  ${GRANCLOCK_VERSION_CPP}
  RunOptions.cpp
  ConfigCommand.cpp
  CyclesCommand.cpp
  FluxSurfaceCommand.cpp
  FluxCommands.cpp
  AnalysisCommands.cpp
  ReproduceCommand.cpp
  MdCommand.cpp
  BenchCommand.cpp
  SweepCommand.cpp
  ViewCommand.cpp)
add_library(granclock::app ALIAS granclock_app)
add_dependencies(granclock_app granclock_version_text)
target_link_libraries(granclock_app PUBLIC granclock::io granclock::sweep granclock::report CLI11::CLI11
                      PRIVATE granclock::warnings)

add_executable(granclock main.cpp)
target_link_libraries(granclock PRIVATE granclock::app granclock::warnings)
