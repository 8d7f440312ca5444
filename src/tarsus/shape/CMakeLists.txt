tarsus_add_module(shape
  SOURCES voxel_grid.cpp connectivity.cpp voxelize.cpp surface.cpp mesh_topology.cpp decimate.cpp
          mass_properties.cpp mesh_io.cpp bracket.cpp mesh_voxelize.cpp self_intersection.cpp
          leg_mesh.cpp stock_legs.cpp voxel_json.cpp mesh_svg.cpp
  DEPS tarsus::core tarsus::genome nlohmann_json::nlohmann_json OpenMeshCore OpenMeshTools tomlplusplus::tomlplusplus)
