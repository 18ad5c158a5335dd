# 3-D pictures of the cell with POV-Ray (an MD snapshot -> .pov scene -> PNG). povray is looked up in
# PATH when a picture is rendered, so building does not need it (scripts/install-deps installs it).
# The viewer page (ViewerPage) inlines three.js r111 from Debian's libjs-three: found here, read
# when a page is written (never copied into the repository).
find_file(GRANCLOCK_THREE_JS three.min.js PATHS /usr/share/javascript/three NO_DEFAULT_PATH)
find_file(GRANCLOCK_ORBIT_CONTROLS_JS OrbitControls.js PATHS /usr/share/javascript/three/examples/js/controls
          NO_DEFAULT_PATH)
if(NOT GRANCLOCK_THREE_JS OR NOT GRANCLOCK_ORBIT_CONTROLS_JS)
  message(FATAL_ERROR "three.js not found (/usr/share/javascript/three/three.min.js and "
                      "examples/js/controls/OrbitControls.js): install the Debian package libjs-three "
                      "(scripts/install-deps)")
endif()

add_library(granclock_render STATIC CellRender.cpp XyzSnapshot.cpp ViewerPage.cpp ViewerTemplate.cpp)
add_library(granclock::render ALIAS granclock_render)
target_link_libraries(granclock_render PUBLIC granclock::core granclock::md PRIVATE granclock::io fmt::fmt granclock::warnings)
set_source_files_properties(ViewerPage.cpp PROPERTIES COMPILE_DEFINITIONS
  "GRANCLOCK_THREE_JS=\"${GRANCLOCK_THREE_JS}\";GRANCLOCK_ORBIT_CONTROLS_JS=\"${GRANCLOCK_ORBIT_CONTROLS_JS}\"")
