tarsus_add_tests(analysis DEPS tarsus::analysis)
