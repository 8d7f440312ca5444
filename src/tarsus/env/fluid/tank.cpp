#include "tarsus/env/fluid/tank.hpp"

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tarsus/core/file_io.hpp"
#include "tarsus/env/fluid/particle_sampling.hpp"

namespace tarsus::fluid {

namespace {

constexpr char kMagic[8] = {'T', 'S', 'P', 'H', 'T', 'A', 'N', 'K'};
// Part of the hash: bump it whenever the solver or the relaxation changes what a relaxed
// tank looks like (the parameters alone do not cover code changes; an old tank would be
// silently reused). 1: DFSPH of 2026-12-12. 2: relaxed in equal steps (no short last step).
constexpr std::uint32_t kVersion = 2;

std::uint64_t fnv(std::uint64_t h, const void* data, std::size_t n) {
  const auto* b = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) {
    h ^= b[i];
    h *= 1099511628211ull;
  }
  return h;
}

}  // namespace

std::vector<Vec3> container_walls(const FluidParams& p, const Vec3& lo, const Vec3& hi) {
  // Walls always sit ½ d0 behind the wall plane, one spacing from the first lattice layer
  // (the calibrated boundary_offset is for bodies; closer walls start the fill compressed).
  (void)p.boundary_offset;
  const double off = 0.5 * p.spacing_m;
  return sample_box_surface(lo - Vec3::Constant(off), hi + Vec3(off, off, 0.0), p.spacing_m,
                            /*open_top=*/true);
}

TankScene make_tank_scene(const FluidParams& p, const TankSpec& t) {
  TankScene s;
  const Vec3 lo(-0.5 * t.size_x_m, -0.5 * t.size_y_m, -t.depth_m);
  const Vec3 hi(0.5 * t.size_x_m, 0.5 * t.size_y_m, 0.0);
  s.fluid = fill_block(lo, hi, p.spacing_m);
  s.walls = container_walls(p, lo, Vec3(hi.x(), hi.y(), t.freeboard_m));
  s.domain_lo = lo;
  s.domain_hi = Vec3(hi.x(), hi.y(), t.freeboard_m + 0.1);
  return s;
}

void relax(DfsphSolver& solver, double time_s) {
  double t = 0.0;
  const double fade = 0.75 * time_s;
  while (t < time_s - 1e-12) {
    const double dt = solver.even_dt(time_s - t);
    solver.step(dt);
    t += dt;
    if (t < fade) solver.scale_velocities(1.0 - 0.2 * (1.0 - t / fade));
  }
  solver.scale_velocities(0.0);
}

std::uint64_t tank_hash(const FluidParams& p, const TankSpec& t) {
  std::ostringstream os;
  os.precision(17);
  FluidParams relaxing = p;
  relaxing.active_margin_m = 0.0;  // the relaxation has no body: the window plays no part
  os << "v" << kVersion << fluid_to_toml(relaxing) << t.size_x_m << ' ' << t.size_y_m << ' ' << t.depth_m
     << ' ' << t.freeboard_m << ' ' << t.relax_time_s;
  const std::string s = os.str();
  return fnv(1469598103934665603ull, s.data(), s.size());
}

std::string default_cache_dir() {
  if (const char* d = std::getenv("TARSUS_CACHE_DIR"); d && *d) return d;
  if (const char* d = std::getenv("XDG_CACHE_HOME"); d && *d) return std::string(d) + "/tarsus";
  if (const char* d = std::getenv("HOME"); d && *d) return std::string(d) + "/.cache/tarsus";
  return ".tarsus-cache";
}

bool read_tank_cache(const std::string& path, std::uint64_t hash, std::vector<Vec3>& out) {
  std::ifstream f(path, std::ios::binary);
  if (!f) return false;
  char magic[8];
  std::uint32_t version = 0;
  std::uint64_t h = 0, n = 0;
  f.read(magic, 8);
  f.read(reinterpret_cast<char*>(&version), sizeof version);
  f.read(reinterpret_cast<char*>(&h), sizeof h);
  f.read(reinterpret_cast<char*>(&n), sizeof n);
  if (!f || std::memcmp(magic, kMagic, 8) != 0 || version != kVersion || h != hash ||
      n > (1u << 26))
    return false;
  std::vector<double> xyz(3 * n);
  f.read(reinterpret_cast<char*>(xyz.data()), static_cast<std::streamsize>(xyz.size() * 8));
  if (!f) return false;
  out.resize(n);
  for (std::size_t i = 0; i < n; ++i) out[i] = Vec3(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
  return true;
}

void write_tank_cache(const std::string& path, std::uint64_t hash, const std::vector<Vec3>& pts) {
  std::string buf(kMagic, 8);
  auto put = [&buf](const void* d, std::size_t n) {
    buf.append(static_cast<const char*>(d), n);
  };
  put(&kVersion, sizeof kVersion);
  put(&hash, sizeof hash);
  const std::uint64_t n = pts.size();
  put(&n, sizeof n);
  for (const Vec3& p : pts) put(p.data(), 3 * sizeof(double));
  write_file_atomic(path, buf);
}

std::vector<Vec3> relaxed_tank(const FluidParams& p, const TankSpec& t,
                               const std::string& cache_dir, bool* from_cache) {
  const std::uint64_t hash = tank_hash(p, t);
  std::string path;
  if (cache_dir != "-") {
    const std::string dir = cache_dir.empty() ? default_cache_dir() : cache_dir;
    std::ostringstream name;
    name << dir << "/fluid-tank-" << std::hex << hash << ".bin";
    path = name.str();
    std::vector<Vec3> pts;
    if (read_tank_cache(path, hash, pts)) {
      if (from_cache) *from_cache = true;
      return pts;
    }
  }
  if (from_cache) *from_cache = false;
  TankScene s = make_tank_scene(p, t);
  DfsphSolver solver(p, s.domain_lo, s.domain_hi);
  solver.set_fluid(s.fluid);
  solver.set_static_boundary(s.walls);
  relax(solver, t.relax_time_s);
  std::vector<Vec3> pts(solver.fluid_count());
  for (std::size_t i = 0; i < pts.size(); ++i) pts[i] = solver.position(i);
  if (!path.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(std::filesystem::path(path).parent_path(), ec);
    try {
      write_tank_cache(path, hash, pts);
    } catch (const std::exception&) {
      // An unwritable cache only costs the next run a rebuild.
    }
  }
  return pts;
}

}  // namespace tarsus::fluid
