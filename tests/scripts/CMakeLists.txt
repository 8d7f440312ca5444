# The project's scripts (scripts/), run as a user runs them, with the built binary.
tarsus_add_tests(scripts DEPS tarsus::core nlohmann_json::nlohmann_json)
if(TARGET test_scripts_checkpoint_test)
  add_dependencies(test_scripts_checkpoint_test tarsus)
endif()
if(TARGET test_scripts_study_workstation_test)
  add_dependencies(test_scripts_study_workstation_test tarsus)
endif()
