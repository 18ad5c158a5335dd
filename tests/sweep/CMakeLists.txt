# tests of src/sweep (issue #3)
granclock_add_test(test_sweep_plan SOURCES test_sweep_plan.cpp LIBS granclock::sweep LABELS sweep)
granclock_add_test(test_sweep_resume SOURCES test_sweep_resume.cpp LIBS granclock::sweep LABELS sweep)
