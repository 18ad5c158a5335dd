# test_cell_render also runs povray (scripts/install-deps); without it the render tests fail and say so.
granclock_add_test(test_cell_render SOURCES test_cell_render.cpp LIBS granclock::render LABELS render)
# The reader against the real writer (write_md_snapshot, in granclock::io).
granclock_add_test(test_xyz_snapshot_reader SOURCES test_xyz_snapshot_reader.cpp LIBS granclock::render granclock::io
                   LABELS render io)
