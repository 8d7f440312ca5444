tarsus_add_tests(run DEPS tarsus::run)
# The MPI tests launch the tarsus binary, and a probe program of their own, under mpirun.
if(TARGET test_run_mpi_evaluator_test)
  add_dependencies(test_run_mpi_evaluator_test tarsus)
  if(TARSUS_WITH_MPI AND MPIEXEC_EXECUTABLE)
    add_executable(tarsus_mpi_report_probe mpi_report_probe.cpp)
    target_link_libraries(tarsus_mpi_report_probe PRIVATE tarsus::run)
    tarsus_target_settings(tarsus_mpi_report_probe)
    add_dependencies(test_run_mpi_evaluator_test tarsus_mpi_report_probe)
    target_compile_definitions(test_run_mpi_evaluator_test PRIVATE TARSUS_MPIEXEC="${MPIEXEC_EXECUTABLE}"
      TARSUS_MPI_PROBE="$<TARGET_FILE:tarsus_mpi_report_probe>")
  endif()
endif()
