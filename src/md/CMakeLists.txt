# The event-driven MD engine. (Placeholder until the engine lands: an empty library.)
add_library(granclock_md INTERFACE)
add_library(granclock::md ALIAS granclock_md)
target_link_libraries(granclock_md INTERFACE granclock::core)
