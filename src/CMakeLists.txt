# One library per subsystem; the physics libraries (core, flux, analysis, md) do no file I/O.
#   granclock_core      configuration structs and the key table (validation)
#   granclock_flux      the flux model: flux laws, temperature, integrators, linear stability
#   granclock_analysis  states and clustering order from compartment counts (MODEL.md §6)
#   granclock_md        the event-driven MD engine (geometry, events, collision rules)
#   granclock_io        files: TOML configs, CSV/JSON outputs, gnuplot figures
#   granclock_render    3-D pictures of the cell (POV-Ray scenes of MD snapshots)
#   granclock_report    the reproduce report: claims decided from data, figures, Markdown and HTML
#   granclock_app       the sub-commands and the sweep driver, used by the executable and tests
# granclock::physics is the facade that links every physics library.
add_subdirectory(core)
add_subdirectory(flux)
add_subdirectory(analysis)
add_subdirectory(md)
add_subdirectory(io)
add_subdirectory(sweep)
add_subdirectory(render)
add_subdirectory(report)
add_subdirectory(cli)
if(GRANCLOCK_PYTHON)
  add_subdirectory(python)
endif()

add_library(granclock_physics INTERFACE)
add_library(granclock::physics ALIAS granclock_physics)
target_link_libraries(granclock_physics INTERFACE granclock::core granclock::flux granclock::analysis
                      granclock::md)
