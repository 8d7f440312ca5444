#include "tarsus/fea/load_case.hpp"

#include <algorithm>
#include <array>
#include <limits>

namespace tarsus::fea {

namespace {

struct FaceDef {
  std::array<int, 3> normal;               // outward normal (and neighbour offset)
  std::array<std::array<int, 3>, 4> nodes;  // corner offsets of the face
};

// The six faces of a voxel with their corner offsets.
constexpr std::array<FaceDef, 6> kFaces{{
    {{-1, 0, 0}, {{{0, 0, 0}, {0, 1, 0}, {0, 1, 1}, {0, 0, 1}}}},
    {{1, 0, 0}, {{{1, 0, 0}, {1, 1, 0}, {1, 1, 1}, {1, 0, 1}}}},
    {{0, -1, 0}, {{{0, 0, 0}, {1, 0, 0}, {1, 0, 1}, {0, 0, 1}}}},
    {{0, 1, 0}, {{{0, 1, 0}, {1, 1, 0}, {1, 1, 1}, {0, 1, 1}}}},
    {{0, 0, -1}, {{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}}},
    {{0, 0, 1}, {{{0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}}}},
}};

}  // namespace

int bottom_layer(const VoxelGrid& g) {
  for (int j = g.ny() - 1; j >= 0; --j)
    for (int k = 0; k < g.nz(); ++k)
      for (int i = 0; i < g.nx(); ++i)
        if (g.at(i, j, k)) return j;
  return -1;
}

std::vector<int> bottom_face_nodes(const VoxelMesh& mesh, const VoxelGrid& g) {
  std::vector<int> nodes;
  const int jb = bottom_layer(g);
  if (jb < 0) return nodes;
  for (int c = 0; c <= g.nz(); ++c)
    for (int a = 0; a <= g.nx(); ++a) {
      // A lattice point on the plane y = (jb+1)h belongs to the bottom face if one of the
      // (up to four) layer-jb voxels around it is occupied.
      bool on_face = false;
      for (int di = -1; di <= 0 && !on_face; ++di)
        for (int dk = -1; dk <= 0 && !on_face; ++dk) on_face = g.get(a + di, jb, c + dk);
      if (on_face) nodes.push_back(mesh.node_at(a, jb + 1, c));
    }
  return nodes;
}

Eigen::VectorXd assemble_loads(const LoadCase& lc, const VoxelMesh& mesh, const VoxelGrid& g) {
  Eigen::VectorXd f = Eigen::VectorXd::Zero(3 * static_cast<Eigen::Index>(mesh.node_count()));
  const double h = mesh.h_m;
  const auto add = [&](int node, const Vec3& force) { f.segment<3>(3 * node) += force; };

  for (const FacePressure& p : lc.pressures) {
    const Vec3 d = p.direction.normalized();
    for (const auto& v : mesh.element_voxel) {
      for (const FaceDef& face : kFaces) {
        if (g.get(v[0] + face.normal[0], v[1] + face.normal[1], v[2] + face.normal[2])) continue;
        const Vec3 n(face.normal[0], face.normal[1], face.normal[2]);
        const double facing = -n.dot(d);
        if (facing <= 0.0) continue;  // faces away from the oncoming material
        const double centre_y = (v[1] + 0.5 + 0.5 * face.normal[1]) * h;
        if (centre_y < p.min_y_m) continue;
        const Vec3 quarter = 0.25 * p.pressure_pa * h * h * facing * d;
        for (const auto& o : face.nodes) add(mesh.node_at(v[0] + o[0], v[1] + o[1], v[2] + o[2]), quarter);
      }
    }
  }

  if (!lc.bottom_force_n.isZero(0.0)) {
    const std::vector<int> nodes = bottom_face_nodes(mesh, g);
    for (int node : nodes) add(node, lc.bottom_force_n / static_cast<double>(nodes.size()));
  }

  for (const PointForce& pf : lc.point_forces) {
    int best = -1;
    double best_d2 = std::numeric_limits<double>::infinity();
    for (int n = 0; n < mesh.node_count(); ++n) {
      const double d2 = (mesh.node_position_m(n) - pf.position_m).squaredNorm();
      if (d2 < best_d2) {
        best_d2 = d2;
        best = n;
      }
    }
    if (best >= 0 && best_d2 <= 0.25 * h * h) add(best, pf.force_n);
  }
  return f;
}

LoadCase load_case_from_environment(const EnvironmentLoads& env, const VoxelGrid& g) {
  LoadCase lc;
  lc.name = env.environment;
  const int jb = bottom_layer(g);
  const double foot_y = (jb + 1) * g.voxel_size_m();
  if (env.contact_pressure_pa > 0.0 && env.immersion_depth_m > 0.0) {
    lc.pressures.push_back(
        FacePressure{env.contact_pressure_pa, env.pressure_direction, foot_y - env.immersion_depth_m});
  }
  lc.bottom_force_n = env.peak_foot_force_n;
  return lc;
}

}  // namespace tarsus::fea
