tarsus_add_module(core
  SOURCES error.cpp rng.cpp file_io.cpp mean_se.cpp
  DEPS Eigen3::Eigen)
