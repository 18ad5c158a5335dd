# Google Benchmark micro-benchmarks of the MD engine's hot paths (pair prediction, event queue).
# Whole-engine throughput is `granclock bench` (docs/PERFORMANCE.md).
add_executable(granclock_microbench md_microbench.cpp)
target_link_libraries(granclock_microbench PRIVATE granclock::md benchmark::benchmark benchmark::benchmark_main
                      granclock::warnings)

# Instruction counts per collision under callgrind (docs/PERFORMANCE.md).
add_executable(granclock_instruction_count md_instruction_count.cpp)
target_link_libraries(granclock_instruction_count PRIVATE granclock::md granclock::warnings)

# A design experiment: cell transits, corridors and neighbour lists in one small code base (docs/PERFORMANCE.md).
add_executable(granclock_neighbour_search_prototype neighbour_search_prototype.cpp)
target_link_libraries(granclock_neighbour_search_prototype PRIVATE granclock::warnings)
