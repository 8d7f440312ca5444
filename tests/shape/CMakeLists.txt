tarsus_add_tests(shape DEPS tarsus::shape)
