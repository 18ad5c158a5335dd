# tests of src/sweep (issue #3)
granclock_add_test(test_sweep_plan SOURCES test_sweep_plan.cpp LIBS granclock::sweep LABELS sweep)
granclock_add_test(test_sweep_resume SOURCES test_sweep_resume.cpp LIBS granclock::sweep LABELS sweep)
granclock_add_test(test_sweep_collect SOURCES test_sweep_collect.cpp LIBS granclock::sweep LABELS sweep)
# End-to-end through the granclock executable (a flux-model sweep killed and resumed, Slurm scripts).
granclock_add_test(test_sweep_cli SOURCES test_sweep_cli.cpp LIBS granclock::sweep LABELS sweep e2e)
add_dependencies(test_sweep_cli granclock)
