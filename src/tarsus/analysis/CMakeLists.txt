tarsus_add_module(analysis
  SOURCES mann_whitney.cpp validation.cpp
  DEPS tarsus::core)
