tarsus_add_module(run
  SOURCES sqlite.cpp objective_registry.cpp shape_target_objective.cpp evaluator.cpp
          record_json.cpp run_config.cpp store.cpp runner.cpp leg_export.cpp progress.cpp
          run_directory.cpp experiment.cpp stride_objective.cpp
  DEPS tarsus::core tarsus::genome tarsus::shape tarsus::robot tarsus::env tarsus::sim tarsus::evo SQLite::SQLite3
       tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json Threads::Threads)
