tarsus_add_module(fea
  SOURCES material.cpp hex8.cpp voxel_mesh.cpp load_case.cpp solver.cpp screen.cpp
          calculix.cpp validation.cpp loads_file.cpp
  DEPS tarsus::core tarsus::shape Eigen3::Eigen tomlplusplus::tomlplusplus)
