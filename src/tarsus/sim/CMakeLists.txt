tarsus_add_module(sim
  SOURCES stride.cpp evaluate.cpp vtk.cpp fea_loads.cpp
  DEPS tarsus::core tarsus::genome tarsus::shape tarsus::fea tarsus::robot tarsus::env)
# Where the stored FEA loads of the environment presets live by default (configs/<env>/
# <preset>.fea-loads.toml; $TARSUS_CONFIG_DIR overrides it at run time).
set_source_files_properties(fea_loads.cpp PROPERTIES
  COMPILE_DEFINITIONS TARSUS_DEFAULT_CONFIG_DIR="${PROJECT_SOURCE_DIR}/configs")
