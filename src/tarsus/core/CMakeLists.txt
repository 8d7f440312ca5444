tarsus_add_module(core
  SOURCES error.cpp rng.cpp file_io.cpp mean_se.cpp core_share.cpp
  DEPS Eigen3::Eigen)
# core_share.cpp asks OpenMP for its default team (omp_get_max_threads).
if(TARSUS_WITH_OPENMP)
  target_link_libraries(tarsus_core PRIVATE OpenMP::OpenMP_CXX)
endif()
