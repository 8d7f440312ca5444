tarsus_add_tests(robot DEPS tarsus::robot)
