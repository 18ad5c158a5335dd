granclock_add_test(test_clustering SOURCES test_clustering.cpp LIBS granclock::analysis LABELS analysis)
granclock_add_test(test_dissolution SOURCES test_dissolution.cpp LIBS granclock::analysis LABELS analysis)
granclock_add_test(test_window_flux SOURCES test_window_flux.cpp LIBS granclock::analysis LABELS analysis)
