tarsus_add_module(shape
  SOURCES voxel_grid.cpp connectivity.cpp voxelize.cpp surface.cpp mesh_topology.cpp decimate.cpp
          mass_properties.cpp mesh_io.cpp bracket.cpp
  DEPS tarsus::core tarsus::genome OpenMeshCore OpenMeshTools tomlplusplus::tomlplusplus)
