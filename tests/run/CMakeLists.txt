tarsus_add_tests(run DEPS tarsus::run)
# The MPI tests launch the tarsus binary under mpirun.
if(TARGET test_run_mpi_evaluator_test)
  add_dependencies(test_run_mpi_evaluator_test tarsus)
  if(TARSUS_WITH_MPI AND MPIEXEC_EXECUTABLE)
    target_compile_definitions(test_run_mpi_evaluator_test PRIVATE TARSUS_MPIEXEC="${MPIEXEC_EXECUTABLE}")
  endif()
endif()
