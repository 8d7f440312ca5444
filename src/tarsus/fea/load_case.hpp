#pragma once
// Loads for the FEA screen.
//
// A LoadCase is what one environment puts on a leg, conservatively:
//  * a face traction on the part of the leg that enters the material: every exposed voxel
//    face whose centre lies at y ≥ min_y_m (y grows down the leg from the top face) and that
//    faces the oncoming material (outward normal n with n·d < 0, d the load direction)
//    carries p·A·(−n·d)·d, i.e. pressure p on the area projected normal to d, spread equally
//    over the face's four nodes;
//  * a force on the foot: split equally over the nodes of the bottom face (the y = max faces
//    of the lowest occupied layer's voxels), the peak foot force;
//  * optional point forces, each on the node nearest its position if that node lies within
//    half a voxel edge (otherwise the material it acted on has broken off: dropped).
//
// The magnitudes per environment come from the environment models (EnvironmentLoads below),
// never from constants in this module.
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "tarsus/core/vec.hpp"
#include "tarsus/fea/voxel_mesh.hpp"
#include "tarsus/shape/voxel_grid.hpp"

namespace tarsus::fea {

struct FacePressure {
  double pressure_pa = 0.0;          // on the projected area normal to direction
  Vec3 direction = Vec3::UnitX();    // unit vector the material pushes the leg along
  double min_y_m = 0.0;              // faces with centre y ≥ this are loaded
};

struct PointForce {
  Vec3 position_m = Vec3::Zero();  // grid frame
  Vec3 force_n = Vec3::Zero();
};

struct LoadCase {
  std::string name;
  std::vector<FacePressure> pressures;
  Vec3 bottom_force_n = Vec3::Zero();  // split equally over the bottom-face nodes
  std::vector<PointForce> point_forces;
};

// The loads of one environment preset, measured by the environment model: `tarsus
// fea-loads` (sim/fea_loads.hpp) runs strides of random legs and stores a high percentile
// of the per-stride peaks × a safety factor in configs/<env>/<preset>.fea-loads.toml
// (fea/loads_file.hpp). No numbers live here.
struct EnvironmentLoads {
  std::string environment;            // "soil", "gravel", "fluid", ...
  double contact_pressure_pa = 0.0;   // high percentile of contact pressure on the leg
  Vec3 pressure_direction = Vec3::UnitX();  // dominant direction of the material's push
  double immersion_depth_m = 0.0;     // how far above the foot tip the material reaches
  Vec3 peak_foot_force_n = Vec3::Zero();  // peak force on the foot (bottom face)
  std::string provenance;             // how and when the numbers were generated
};

// The load case of an environment for a leg: pressure on faces within immersion_depth_m
// of the leg's lowest face, plus the peak foot force on the bottom face.
LoadCase load_case_from_environment(const EnvironmentLoads& env, const VoxelGrid& grid);

// Lowest occupied layer j (the foot), −1 for an empty grid.
int bottom_layer(const VoxelGrid& grid);

// Node ids of the bottom face: the y = (j_bottom + 1)·h faces of layer j_bottom's voxels.
std::vector<int> bottom_face_nodes(const VoxelMesh& mesh, const VoxelGrid& grid);

// The nodal force vector (3·n_nodes, N; x, y, z per node) of a load case on a mesh. Loads on
// fixed nodes are kept in the vector (they go to the support).
Eigen::VectorXd assemble_loads(const LoadCase& lc, const VoxelMesh& mesh, const VoxelGrid& grid);

}  // namespace tarsus::fea
