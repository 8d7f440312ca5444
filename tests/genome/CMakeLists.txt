tarsus_add_tests(genome DEPS tarsus::genome nlohmann_json::nlohmann_json)
