tarsus_add_module(evo
  SOURCES operators.cpp selection.cpp ga.cpp
  DEPS tarsus::core tarsus::genome)
