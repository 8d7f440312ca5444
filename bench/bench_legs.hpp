#pragma once
// Shared by the stride benchmarks: a leg (surface mesh and tibia inertia) from a genome
// fixture in <repo>/tests/data/genomes, the path of a stock leg in <repo>/baselines, and
// the process's processor time.
#include <time.h>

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

// The stock legs of `tarsus baseline`, in the order of the BM_*StockLeg/K arguments.
inline constexpr const char* kStockLegs[] = {"cylinder_round_foot", "square_rod", "paddle_foot",
                                             "forked_foot"};

// <repo>/baselines/<name>.stl (the stock legs of `tarsus baseline`).
inline std::string stock_leg_path(const std::string& name) {
  const std::string here = __FILE__;
  return here.substr(0, here.rfind('/')) + "/../baselines/" + name + ".stl";
}

// Processor time of the process (CLOCK_PROCESS_CPUTIME_ID): the one-core cost on a
// shared machine.
inline double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace tarsus::bench
