granclock_add_test(test_config_file SOURCES test_config_file.cpp LIBS granclock::io LABELS io)
granclock_add_test(test_counts_csv SOURCES test_counts_csv.cpp LIBS granclock::io LABELS io)
