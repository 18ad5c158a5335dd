# 3-D pictures of the cell with POV-Ray (an MD snapshot -> .pov scene -> PNG). povray is looked up in
# PATH when a picture is rendered, so building does not need it (scripts/install-deps installs it).
add_library(granclock_render STATIC CellRender.cpp XyzSnapshot.cpp)
add_library(granclock::render ALIAS granclock_render)
target_link_libraries(granclock_render PUBLIC granclock::core PRIVATE fmt::fmt granclock::warnings)
