#pragma once
// The water tank (DESIGN §3): a box of fluid particles over the container, walls and floor
// as one layer of Akinci boundary particles, relaxed once per configuration and cached.
//
// Geometry: the fluid fills x ∈ [−L_x/2, L_x/2], y ∈ [−L_y/2, L_y/2], z ∈ [−depth, 0]
// (undisturbed surface at z = 0); particles on the lattice of cell centres, so the first
// layer is ½d0 from each wall. Wall particles sit boundary_offset·d0 behind the wall plane
// (½d0 by default): a fluid particle never starts closer than d0 to a boundary particle,
// which is what keeps the first steps from exploding (REFERENCES: particles started too
// close to a wall exploded). Relaxation then runs the solver with decaying velocity damping
// until the tank is at rest.
//
// Cache: <dir>/fluid-tank-<hash>.bin, a binary file "TSPHTANK", format version, 64-bit hash
// of every parameter that shapes the tank, particle count, then x,y,z doubles. The directory
// is $TARSUS_CACHE_DIR, else $XDG_CACHE_HOME/tarsus, else ~/.cache/tarsus (overridable per
// call). A file with another version or hash is ignored and rebuilt; writes are atomic.
#include <cstdint>
#include <string>
#include <vector>

#include "tarsus/core/vec.hpp"
#include "tarsus/env/fluid/dfsph_solver.hpp"
#include "tarsus/env/fluid/fluid_params.hpp"

namespace tarsus::fluid {

struct TankSpec {
  double size_x_m = 0.36;
  double size_y_m = 0.24;
  double depth_m = 0.07;
  double freeboard_m = 0.06;   // wall height above the surface (splashes stay inside)
  double relax_time_s = 0.4;   // simulated relaxation time
};

struct TankScene {
  std::vector<Vec3> fluid;
  std::vector<Vec3> walls;
  Vec3 domain_lo = Vec3::Zero(), domain_hi = Vec3::Zero();  // where fluid may be
};

// Lattice fill and walls (unrelaxed).
TankScene make_tank_scene(const FluidParams& p, const TankSpec& t);

// Walls of an open box [lo, hi] as boundary particles offset behind its faces.
std::vector<Vec3> container_walls(const FluidParams& p, const Vec3& lo, const Vec3& hi);

// Runs the solver for `time_s` with velocity damping that fades out over the first 3/4,
// at the stable step (≤ max_dt_s).
void relax(DfsphSolver& solver, double time_s);

// Hash of everything that shapes a relaxed tank (params, spec, format version).
std::uint64_t tank_hash(const FluidParams& p, const TankSpec& t);

std::string default_cache_dir();

// The relaxed fluid positions: loaded from the cache when a valid file exists, otherwise
// built, relaxed and written (cache_dir empty: default_cache_dir(); "-" disables caching).
// `from_cache` (optional) tells which happened.
std::vector<Vec3> relaxed_tank(const FluidParams& p, const TankSpec& t,
                               const std::string& cache_dir = {}, bool* from_cache = nullptr);

// Cache file I/O (exposed for tests). read returns false on a missing/invalid file.
bool read_tank_cache(const std::string& path, std::uint64_t hash, std::vector<Vec3>& out);
void write_tank_cache(const std::string& path, std::uint64_t hash, const std::vector<Vec3>& pts);

}  // namespace tarsus::fluid
