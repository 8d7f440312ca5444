// Geometry pipeline per leg: genome → voxels → smoothed, decimated mesh → binary STL in
// memory, and its stages. Genomes: 64 uniform random ones, cycled.
#include <benchmark/benchmark.h>

#include <vector>

#include "tarsus/genome/genome.hpp"
#include "tarsus/shape/mass_properties.hpp"
#include "tarsus/shape/mesh_io.hpp"
#include "tarsus/shape/surface.hpp"
#include "tarsus/shape/voxelize.hpp"

namespace {

using namespace tarsus;

const std::vector<Genome>& genomes() {
  static const std::vector<Genome> g = [] {
    std::vector<Genome> out;
    for (int s = 0; s < 64; ++s) {
      Rng rng(static_cast<std::uint64_t>(s));
      out.push_back(random_genome(rng));
    }
    return out;
  }();
  return g;
}

void BM_GenomeToStl(benchmark::State& state) {
  std::size_t i = 0;
  for (auto _ : state) {
    const VoxelizeResult v = voxelize(genomes()[i++ % genomes().size()]);
    const SurfaceResult s = build_surface(v.grid);
    const std::string stl = mesh_to_stl(s.mesh);
    benchmark::DoNotOptimize(stl.data());
  }
}
BENCHMARK(BM_GenomeToStl)->Unit(benchmark::kMillisecond);

void BM_Voxelize(benchmark::State& state) {
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(voxelize(genomes()[i++ % genomes().size()]).grid.count());
}
BENCHMARK(BM_Voxelize)->Unit(benchmark::kMillisecond);

void BM_Surface(benchmark::State& state) {
  std::vector<VoxelGrid> grids;
  for (const Genome& g : genomes()) grids.push_back(voxelize(g).grid);
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(build_surface(grids[i++ % grids.size()]).mesh.face_count());
}
BENCHMARK(BM_Surface)->Unit(benchmark::kMillisecond);

void BM_SurfaceOpenMeshDecimater(benchmark::State& state) {
  std::vector<VoxelGrid> grids;
  for (const Genome& g : genomes()) grids.push_back(voxelize(g).grid);
  SurfaceOptions o;
  o.use_openmesh = true;
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(build_surface(grids[i++ % grids.size()], o).mesh.face_count());
}
BENCHMARK(BM_SurfaceOpenMeshDecimater)->Unit(benchmark::kMillisecond)->Iterations(20);

}  // namespace
BENCHMARK_MAIN();
