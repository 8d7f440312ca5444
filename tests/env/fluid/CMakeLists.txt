tarsus_add_tests(env_fluid DEPS tarsus::env)
