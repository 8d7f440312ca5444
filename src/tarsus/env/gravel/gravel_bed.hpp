#pragma once
// Bed preparation: a loose random cloud of spheres (random sequential addition) falls into
// the container and settles until every grain sleeps; it is trimmed to the material depth,
// settled again and shifted so the surface is at z = 0 (container centred on the origin,
// floor at z ≈ −depth). Prepared
// once per material and container and cached in a binary file keyed by a hash of every
// parameter and the format version; every evaluation loads it.
#include <filesystem>
#include <memory>
#include <string>

#include "tarsus/env/gravel/dem_world.hpp"
#include "tarsus/env/gravel/gravel_params.hpp"

namespace tarsus::gravel {

struct BedSpec {
  GravelParams material;
  double container_x_m = 0.36;   // DESIGN §3
  double container_y_m = 0.24;
  double depth_m = 0.07;         // material depth
  double settle_max_s = 2.0;     // simulated-time cap of each settling phase
};

// 2: random-cloud pour; 3: settled with the half-step contact velocities at t_c/24
// (beds settled by the unstable earlier scheme are not reused); 4: sleep bookkeeping by
// simulated time (quiet time stored in seconds).
inline constexpr std::uint32_t kBedFormatVersion = 4;

// FNV-1a 64 of the spec's canonical text and the format version.
std::uint64_t bed_hash(const BedSpec& spec);

// $TARSUS_CACHE_DIR, else $XDG_CACHE_HOME/tarsus, else $HOME/.cache/tarsus, else
// ./.tarsus-cache.
std::filesystem::path default_cache_dir();
std::filesystem::path bed_cache_path(const BedSpec& spec, const std::filesystem::path& dir);

// The DEM world for a spec (sleep on, no particles).
DemWorld make_bed_world(const BedSpec& spec);
// The contact step used for this spec.
double bed_time_step_s(const DemWorld& w, const BedSpec& spec);

struct BedInfo {
  std::size_t particles = 0;
  double surface_z_m = 0.0;     // after the shift: 0
  double floor_z_m = 0.0;       // floor height after the shift (≈ −depth)
  double simulated_s = 0.0;     // settling time
  double wall_s = 0.0;          // preparation wall time (0 when loaded)
  bool from_cache = false;
  std::filesystem::path path;
};

// Steps until every grain sleeps or max_s passes; returns the simulated time.
double settle_bed(DemWorld& w, double dt, double max_s);

// Pours and settles a bed (no cache).
DemWorld prepare_bed(const BedSpec& spec, BedInfo* info = nullptr);

// Loads the cached bed for spec from dir, or prepares and saves it (atomically). A file
// with another version or hash, or unreadable, is rebuilt. force: rebuild regardless.
DemWorld load_or_prepare_bed(const BedSpec& spec, const std::filesystem::path& dir,
                             BedInfo* info = nullptr, bool force = false);

// Serialised bed (header + DemWorld state) and its reader; read throws
// std::runtime_error when the header does not match spec.
std::string serialize_bed(const DemWorld& w, const BedSpec& spec);
DemWorld deserialize_bed(const std::string& bytes, const BedSpec& spec);

}  // namespace tarsus::gravel
