granclock_add_test(test_config_keys SOURCES test_config_keys.cpp LIBS granclock::core LABELS core)
