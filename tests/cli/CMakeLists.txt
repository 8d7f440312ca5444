tarsus_add_tests(cli DEPS tarsus::core nlohmann_json::nlohmann_json)
