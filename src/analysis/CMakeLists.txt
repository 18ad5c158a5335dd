add_library(granclock_analysis STATIC Clustering.cpp Dissolution.cpp Ensemble.cpp Statistics.cpp WindowFlux.cpp WindowNoise.cpp)
add_library(granclock::analysis ALIAS granclock_analysis)
target_link_libraries(granclock_analysis PUBLIC granclock::core PRIVATE granclock::warnings)
