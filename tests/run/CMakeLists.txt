tarsus_add_tests(run DEPS tarsus::run)
