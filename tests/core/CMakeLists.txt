tarsus_add_tests(core DEPS tarsus::core)
