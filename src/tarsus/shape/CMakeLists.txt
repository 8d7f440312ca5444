tarsus_add_module(shape
  SOURCES voxel_grid.cpp connectivity.cpp
  DEPS tarsus::core tarsus::genome OpenMeshCore OpenMeshTools)
