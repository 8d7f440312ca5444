tarsus_add_tests(sim DEPS tarsus::sim tarsus::genome)
