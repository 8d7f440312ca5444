tarsus_add_module(sim
  SOURCES stride.cpp evaluate.cpp vtk.cpp
  DEPS tarsus::core tarsus::genome tarsus::shape tarsus::fea tarsus::robot tarsus::env)
