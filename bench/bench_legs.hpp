#pragma once
// Shared by the stride benchmarks: a leg (surface mesh and tibia inertia) from a genome
// fixture in <repo>/tests/data/genomes.
#include <string>

#include "tarsus/core/file_io.hpp"
#include "tarsus/genome/genome_json.hpp"
#include "tarsus/robot/dynamics.hpp"
#include "tarsus/shape/mass_properties.hpp"
#include "tarsus/shape/mesh.hpp"
#include "tarsus/shape/surface.hpp"
#include "tarsus/shape/voxelize.hpp"

namespace tarsus::bench {

struct Leg {
  TriangleMesh mesh;
  LinkInertia tibia;
};

inline Leg leg_from_genome(const std::string& file) {
  const std::string here = __FILE__;
  const std::string path = here.substr(0, here.rfind('/')) + "/../tests/data/genomes/" + file;
  const Genome g = genome_from_json(read_text_file(path), path);
  const VoxelGrid grid = voxelize(g).grid;
  Leg leg;
  leg.mesh = build_surface(grid).mesh;
  const MassProperties mp = mass_properties(grid);
  leg.tibia = tibia_link_inertia(mp.mass_kg, mp.com_m, mp.inertia_kgm2, default_leg_model());
  return leg;
}

}  // namespace tarsus::bench
