add_library(granclock_flux STATIC EnergyBalance.cpp FluxLaws.cpp CompartmentGraph.cpp FluxRun.cpp Stability.cpp
                             Dynamics.cpp PeriodicOrbit.cpp Continuation.cpp Attractors.cpp Hopping.cpp)
add_library(granclock::flux ALIAS granclock_flux)
target_link_libraries(granclock_flux PUBLIC granclock::core granclock::analysis Eigen3::Eigen
                      PRIVATE random123 Boost::headers granclock::warnings)
