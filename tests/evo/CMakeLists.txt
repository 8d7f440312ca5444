tarsus_add_tests(evo DEPS tarsus::evo)
