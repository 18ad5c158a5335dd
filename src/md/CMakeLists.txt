# The event-driven MD engine: spheres, walls, partitions with windows, saw-tooth floor, cell grid, calendar queue.
# No file I/O and no CLI here; granclock md / bench live in src/cli.
add_library(granclock_md STATIC
  Simulation.cpp
  PairScan.cpp
  MdSystem.cpp
  Run.cpp
  FluxProbe.cpp
  events/EventTree.cpp
  events/EventCalendar.cpp
  cells/CellGrid.cpp
  cells/GridPlan.cpp
  cells/BoundaryFiling.cpp
  geometry/PartitionWall.cpp
  geometry/CellWalls.cpp
  observables/Observables.cpp)
add_library(granclock::md ALIAS granclock_md)
target_link_libraries(granclock_md PUBLIC granclock::core random123 PRIVATE granclock::warnings)
# sqrt without errno lets the contact-time loop vectorise; results are unchanged (IEEE sqrt).
# No contraction into FMA (which -march=native would allow): the AVX2 pair scan must round as the
# scalar one does, and results must not depend on the target machine's instruction set.
target_compile_options(granclock_md PRIVATE -fno-math-errno -ffp-contract=off)
# No link-time optimisation for the engine, even in the release preset: GCC 12's LTO inlines the
# grid's neighbour queries into the event loop, and case (b) of granclock bench loses 3 % with it
# (paired runs; docs/PERFORMANCE.md). The rest of the program keeps LTO.
set_target_properties(granclock_md PROPERTIES INTERPROCEDURAL_OPTIMIZATION OFF)
