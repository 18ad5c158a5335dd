# Tests of src/md (the EDMD engine) and of `granclock md` / `granclock bench`. Labels: md; slow (> 1 min).
granclock_add_test(test_kinematics SOURCES test_kinematics.cpp LIBS granclock::md LABELS md)
granclock_add_test(test_event_tree SOURCES test_event_tree.cpp LIBS granclock::md LABELS md)
granclock_add_test(test_event_calendar SOURCES test_event_calendar.cpp LIBS granclock::md LABELS md)
granclock_add_test(test_cell_grid SOURCES test_cell_grid.cpp LIBS granclock::md LABELS md)
granclock_add_test(test_grid_plan SOURCES test_grid_plan.cpp LIBS granclock::md LABELS md)
granclock_add_test(test_rules SOURCES test_rules.cpp LIBS granclock::md rapidcheck rapidcheck_gtest LABELS md)
granclock_add_test(test_pair_scan SOURCES test_pair_scan.cpp LIBS granclock::md LABELS md)
granclock_add_test(test_engine SOURCES test_engine.cpp LIBS granclock::md LABELS md)
granclock_add_test(test_invariant_checker SOURCES test_invariant_checker.cpp LIBS granclock::md LABELS md)
granclock_add_test(test_physics SOURCES test_physics.cpp LIBS granclock::md LABELS md)
granclock_add_test(test_run SOURCES test_run.cpp LIBS granclock::md LABELS md)
granclock_add_test(test_md_cli SOURCES test_md_cli.cpp LIBS nlohmann_json::nlohmann_json LABELS md)
add_dependencies(test_md_cli granclock)
# A stop within 2 s of a dense run, then its resume (label e2e: it times a release build).
granclock_add_test(test_md_stop SOURCES test_md_stop.cpp LIBS nlohmann_json::nlohmann_json LABELS md e2e)
add_dependencies(test_md_stop granclock)
granclock_add_test(test_partition_wall SOURCES test_partition_wall.cpp LIBS granclock::md LABELS md)
granclock_add_test(test_flux_probe SOURCES test_flux_probe.cpp LIBS granclock::md LABELS md physics)
granclock_add_test(test_compartment_cell SOURCES test_compartment_cell.cpp LIBS granclock::md LABELS md physics)
# The three states of the paper's MD, one short `granclock md` run each (about 1.5 min in all).
granclock_add_test(test_md_states SOURCES test_md_states.cpp LIBS nlohmann_json::nlohmann_json LABELS md physics e2e)
add_dependencies(test_md_states granclock)
# The soak test: >= 1e9 events of a hot cell, killed and resumed every few minutes (about 15 min).
# Label soak; scripts/test leaves it out unless asked (scripts/test -L soak).
granclock_add_test(test_soak SOURCES test_soak.cpp LIBS nlohmann_json::nlohmann_json LABELS md soak)
add_dependencies(test_soak granclock)
set_tests_properties(test_soak PROPERTIES TIMEOUT 7200)
