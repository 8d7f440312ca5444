tarsus_add_module(run
  SOURCES sqlite.cpp objective_registry.cpp shape_target_objective.cpp evaluator.cpp
          record_json.cpp run_config.cpp store.cpp runner.cpp leg_export.cpp progress.cpp
          run_directory.cpp experiment.cpp stride_objective.cpp status.cpp
  DEPS tarsus::core tarsus::genome tarsus::shape tarsus::robot tarsus::env tarsus::sim tarsus::evo SQLite::SQLite3
       tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json Threads::Threads)
if(TARSUS_WITH_MPI)
  # The MPI evaluator; TARSUS_HAVE_MPI tells the CLI and the tests it is there.
  target_sources(tarsus_run PRIVATE mpi_evaluator.cpp)
  target_link_libraries(tarsus_run PUBLIC MPI::MPI_CXX)
  target_compile_definitions(tarsus_run PUBLIC TARSUS_HAVE_MPI=1)
endif()
