# The measured flux surfaces granclock ships (data/flux_surface.csv, written by granclock
# flux-surface) are compiled in, so flux.law = "measured" needs no file at run time.
set(GC_FLUX_SURFACE_CSV ${PROJECT_SOURCE_DIR}/data/flux_surface.csv)
file(READ ${GC_FLUX_SURFACE_CSV} GC_FLUX_SURFACE_TEXT)
configure_file(FluxSurfaceData.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/FluxSurfaceData.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${GC_FLUX_SURFACE_CSV})

add_library(granclock_flux STATIC EnergyBalance.cpp FluxLaws.cpp FluxSurface.cpp CompartmentGraph.cpp FluxRun.cpp
                             Stability.cpp Dynamics.cpp PeriodicOrbit.cpp Continuation.cpp Attractors.cpp Hopping.cpp
                             ${CMAKE_CURRENT_BINARY_DIR}/FluxSurfaceData.cpp)
add_library(granclock::flux ALIAS granclock_flux)
target_link_libraries(granclock_flux PUBLIC granclock::core granclock::analysis Eigen3::Eigen
                      PRIVATE random123 Boost::headers granclock::warnings)
