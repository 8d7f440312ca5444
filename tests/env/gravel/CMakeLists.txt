tarsus_add_tests(env_gravel DEPS tarsus::env)
