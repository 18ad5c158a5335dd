# test_cell_render also runs povray (scripts/install-deps); without it the render tests fail and say so.
granclock_add_test(test_cell_render SOURCES test_cell_render.cpp LIBS granclock::render LABELS render)
# The reader against the real writer (write_md_snapshot, in granclock::io).
granclock_add_test(test_xyz_snapshot_reader SOURCES test_xyz_snapshot_reader.cpp LIBS granclock::render granclock::io
                   LABELS render io)
# The viewer page: packing, frame choice, inlined three.js, bad run directories.
granclock_add_test(test_viewer_page SOURCES test_viewer_page.cpp LIBS granclock::render granclock::io LABELS render)
# End to end: granclock md -> granclock view -> the page in headless Chromium (software WebGL). Chromium
# is required (scripts/install-deps): without it the test fails and says so.
find_program(GRANCLOCK_CHROMIUM NAMES chromium chromium-browser)
if(NOT GRANCLOCK_CHROMIUM)
  message(WARNING "no chromium: test_view_cli will fail (scripts/install-deps)")
  set(GRANCLOCK_CHROMIUM chromium)
endif()
granclock_add_test(test_view_cli SOURCES test_view_cli.cpp LIBS granclock::io LABELS render cli e2e)
target_compile_definitions(test_view_cli PRIVATE GRANCLOCK_CHROMIUM="${GRANCLOCK_CHROMIUM}")
add_dependencies(test_view_cli granclock)
