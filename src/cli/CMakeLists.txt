add_library(granclock_app STATIC
  RunOptions.cpp
  ConfigCommand.cpp
  FluxCommands.cpp
  AnalysisCommands.cpp
  ReproduceCommand.cpp
  MdCommand.cpp
  BenchCommand.cpp
  SweepCommand.cpp)
add_library(granclock::app ALIAS granclock_app)
target_link_libraries(granclock_app PUBLIC granclock::io granclock::sweep CLI11::CLI11 PRIVATE granclock::warnings)

add_executable(granclock main.cpp)
target_link_libraries(granclock PRIVATE granclock::app granclock::warnings)
