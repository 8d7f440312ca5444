tarsus_add_tests(fea DEPS tarsus::fea)
