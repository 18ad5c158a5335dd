granclock_add_test(test_clustering SOURCES test_clustering.cpp LIBS granclock::analysis LABELS analysis)
