#include "tarsus/env/gravel/gravel_bed.hpp"

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "tarsus/core/file_io.hpp"
#include "tarsus/core/rng.hpp"

namespace tarsus::gravel {
namespace {

constexpr char kMagic[8] = {'T', 'G', 'R', 'V', 'B', 'E', 'D', '\0'};

std::string spec_text(const BedSpec& s) {
  std::ostringstream os;
  os.precision(17);
  os << gravel_key_text(s.material) << ";x=" << s.container_x_m << ";y=" << s.container_y_m
     << ";depth=" << s.depth_m << ";settle=" << s.settle_max_s << ";v=" << kBedFormatVersion;
  return os.str();
}

// Steps until every grain sleeps or max_s passes; returns simulated time.
double settle(DemWorld& w, double dt, double max_s) {
  const long n = long(std::ceil(max_s / dt));
  long k = 0;
  for (; k < n; ++k) {
    w.step(dt);
    if (k % 200 == 0 && w.awake_count() == 0) break;
    if (k % 2000 == 0 && !w.finite()) throw std::runtime_error("gravel bed: settling diverged");
  }
  return double(k) * dt;
}

}  // namespace

std::uint64_t bed_hash(const BedSpec& spec) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : spec_text(spec)) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

std::filesystem::path default_cache_dir() {
  if (const char* d = std::getenv("TARSUS_CACHE_DIR"); d && *d) return d;
  if (const char* d = std::getenv("XDG_CACHE_HOME"); d && *d)
    return std::filesystem::path(d) / "tarsus";
  if (const char* d = std::getenv("HOME"); d && *d)
    return std::filesystem::path(d) / ".cache" / "tarsus";
  return ".tarsus-cache";
}

std::filesystem::path bed_cache_path(const BedSpec& spec, const std::filesystem::path& dir) {
  char name[64];
  std::snprintf(name, sizeof name, "gravel-bed-%016llx.bin",
                static_cast<unsigned long long>(bed_hash(spec)));
  return dir / name;
}

DemWorld make_bed_world(const BedSpec& spec) {
  const double hx = 0.5 * spec.container_x_m, hy = 0.5 * spec.container_y_m;
  DemBox box{-hx, hx, -hy, hy, 0.0, 2.2 * spec.depth_m + 4.0 * spec.material.diameter_m};
  DemSettings s;
  s.sleep = true;
  return DemWorld(dem_material(spec.material), box, s);
}

double bed_time_step_s(const DemWorld& w, const BedSpec& spec) {
  return spec.material.time_step_s > 0.0 ? spec.material.time_step_s : w.default_time_step_s();
}

DemWorld prepare_bed(const BedSpec& spec, BedInfo* info) {
  const auto t0 = std::chrono::steady_clock::now();
  DemWorld w = make_bed_world(spec);
  const GravelParams& g = spec.material;
  const double d_max = g.diameter_m * (1.0 + g.diameter_spread);
  const double pitch = 1.08 * d_max;
  const double hx = 0.5 * spec.container_x_m, hy = 0.5 * spec.container_y_m;
  const int nx = int((2.0 * hx - 0.4 * d_max) / pitch);
  const int ny = int((2.0 * hy - 0.4 * d_max) / pitch);
  // A simple-cubic pour packs ~0.45 of space with 1.08 pitch; settled beds ~0.6: pour
  // 1.45× the depth plus a margin, then trim.
  const int nz = int(std::ceil((1.45 * spec.depth_m + 2.0 * d_max) / pitch));
  Rng rng(g.seed, 0x6772617665ull);
  const double x0 = -0.5 * (nx - 1) * pitch, y0 = -0.5 * (ny - 1) * pitch;
  const double jitter = 0.5 * (pitch - d_max);
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const double r = 0.5 * g.diameter_m * (1.0 + g.diameter_spread * rng.uniform(-1.0, 1.0));
        const Vec3 p(x0 + i * pitch + rng.uniform(-jitter, jitter),
                     y0 + j * pitch + rng.uniform(-jitter, jitter),
                     0.5 * pitch + k * pitch);
        w.add_particle(p, r, Vec3(0.0, 0.0, -0.2));
      }
  const double dt = bed_time_step_s(w, spec);
  double sim = settle(w, dt, spec.settle_max_s);
  // Trim to the depth (centres above depth − r go), then let the top relax.
  w.keep_particles([&](std::size_t i) { return w.position(i).z() + w.radius(i) <= spec.depth_m + 0.5 * d_max; });
  w.sort_spatially();
  w.wake_all();
  sim += settle(w, dt, spec.settle_max_s);
  // Surface: mean over columns (one grain wide, away from walls) of the highest grain top.
  const int cx = std::max(1, int(2.0 * hx / d_max)), cy = std::max(1, int(2.0 * hy / d_max));
  std::vector<double> top(std::size_t(cx) * cy, -1.0);
  for (std::size_t i = 0; i < w.size(); ++i) {
    const Vec3 p = w.position(i);
    const int a = std::min(cx - 1, int((p.x() + hx) / (2.0 * hx) * cx));
    const int b = std::min(cy - 1, int((p.y() + hy) / (2.0 * hy) * cy));
    double& t = top[std::size_t(b) * cx + a];
    t = std::max(t, p.z() + w.radius(i));
  }
  double sum = 0.0;
  int cnt = 0;
  for (int b = 1; b + 1 < cy; ++b)
    for (int a = 1; a + 1 < cx; ++a)
      if (top[std::size_t(b) * cx + a] > 0.0) { sum += top[std::size_t(b) * cx + a]; ++cnt; }
  const double surface = cnt ? sum / cnt : spec.depth_m;
  w.translate(Vec3(0.0, 0.0, -surface));
  w.sleep_all();
  if (info) {
    info->particles = w.size();
    info->surface_z_m = 0.0;
    info->floor_z_m = -surface;
    info->simulated_s = sim;
    info->wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    info->from_cache = false;
  }
  return w;
}

std::string serialize_bed(const DemWorld& w, const BedSpec& spec) {
  std::ostringstream os(std::ios::binary);
  os.write(kMagic, sizeof kMagic);
  const std::uint32_t version = kBedFormatVersion;
  const std::uint64_t hash = bed_hash(spec);
  os.write(reinterpret_cast<const char*>(&version), sizeof version);
  os.write(reinterpret_cast<const char*>(&hash), sizeof hash);
  w.write_state(os);
  return os.str();
}

DemWorld deserialize_bed(const std::string& bytes, const BedSpec& spec) {
  std::istringstream is(bytes, std::ios::binary);
  char magic[8];
  std::uint32_t version = 0;
  std::uint64_t hash = 0;
  is.read(magic, sizeof magic);
  is.read(reinterpret_cast<char*>(&version), sizeof version);
  is.read(reinterpret_cast<char*>(&hash), sizeof hash);
  if (!is || std::memcmp(magic, kMagic, sizeof kMagic) != 0)
    throw std::runtime_error("gravel bed cache: not a bed file");
  if (version != kBedFormatVersion) throw std::runtime_error("gravel bed cache: other version");
  if (hash != bed_hash(spec)) throw std::runtime_error("gravel bed cache: other parameters");
  DemWorld w = make_bed_world(spec);
  w.read_state(is);
  return w;
}

DemWorld load_or_prepare_bed(const BedSpec& spec, const std::filesystem::path& dir,
                             BedInfo* info, bool force) {
  const auto path = bed_cache_path(spec, dir);
  if (!force) {
    std::ifstream in(path, std::ios::binary);
    if (in) {
      std::ostringstream ss;
      ss << in.rdbuf();
      try {
        DemWorld w = deserialize_bed(ss.str(), spec);
        if (info) {
          *info = BedInfo{};
          info->particles = w.size();
          info->floor_z_m = w.box().z_floor;
          info->from_cache = true;
          info->path = path;
        }
        return w;
      } catch (const std::runtime_error&) {
        // stale or damaged: rebuild below
      }
    }
  }
  BedInfo local;
  DemWorld w = prepare_bed(spec, &local);
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  write_file_atomic(path, serialize_bed(w, spec));
  local.path = path;
  if (info) *info = local;
  return w;
}

}  // namespace tarsus::gravel
