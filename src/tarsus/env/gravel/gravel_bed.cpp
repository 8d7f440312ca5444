#include "tarsus/env/gravel/gravel_bed.hpp"

#include <chrono>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <numbers>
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

}  // namespace

double settle_bed(DemWorld& w, double dt, double max_s) {
  const long n = long(std::ceil(max_s / dt));
  long k = 0;
  for (; k < n; ++k) {
    w.step(dt);
    if (k % 200 == 0 && w.awake_count() == 0) break;
    if (k % 2000 == 0 && !w.finite()) throw std::runtime_error("gravel bed: settling diverged");
  }
  return double(k) * dt;
}

namespace {
double settle(DemWorld& w, double dt, double max_s) { return settle_bed(w, dt, max_s); }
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
  DemBox box{-hx, hx, -hy, hy, 0.0, 2.6 * spec.depth_m + 4.0 * spec.material.diameter_m};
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
  const double hx = 0.5 * spec.container_x_m, hy = 0.5 * spec.container_y_m;
  // A loose random cloud (random sequential addition at solid fraction 0.3) collapses
  // into a random packing. A lattice pour does not: with rolling resistance a grain landing
  // almost on top of another stays there (the cap μ_r·R*·F_n holds an offset up to μ_r·r/2)
  // and columns of a simple-cubic stack survive (solid fraction ~0.45 instead of ~0.58).
  // Height: 1.3× the depth at the settled ~0.58, plus a margin, then trimmed.
  const double phi0 = 0.3;
  const double cloud_h = 1.3 * spec.depth_m * 0.58 / phi0 + 2.0 * d_max;
  const double vg = std::numbers::pi / 6.0 * g.diameter_m * g.diameter_m * g.diameter_m;
  const int target = int(phi0 * (2.0 * hx) * (2.0 * hy) * cloud_h / vg);
  Rng rng(g.seed, 0x6772617665ull);
  const double lx = 2.0 * hx - d_max, ly = 2.0 * hy - d_max;  // centre ranges (r off walls)
  const int gx = std::max(1, int(lx / d_max)), gy = std::max(1, int(ly / d_max)),
            gz = std::max(1, int(cloud_h / d_max));
  std::vector<int> head(std::size_t(gx) * gy * gz, -1), next;
  std::vector<Vec3> pos;
  std::vector<double> rad;
  auto cell = [&](const Vec3& p, int& a, int& b, int& c) {
    a = std::min(gx - 1, int((p.x() + 0.5 * lx) / lx * gx));
    b = std::min(gy - 1, int((p.y() + 0.5 * ly) / ly * gy));
    c = std::min(gz - 1, int((p.z() - 0.5 * d_max) / cloud_h * gz));
  };
  for (long tries = 0; int(pos.size()) < target && tries < 50L * target; ++tries) {
    const double r = 0.5 * g.diameter_m * (1.0 + g.diameter_spread * rng.uniform(-1.0, 1.0));
    const Vec3 p(rng.uniform(-0.5 * lx, 0.5 * lx), rng.uniform(-0.5 * ly, 0.5 * ly),
                 0.5 * d_max + rng.uniform(0.0, cloud_h));
    int a, b, c;
    cell(p, a, b, c);
    bool free = true;
    for (int k = std::max(0, c - 1); k <= std::min(gz - 1, c + 1) && free; ++k)
      for (int j = std::max(0, b - 1); j <= std::min(gy - 1, b + 1) && free; ++j)
        for (int i = std::max(0, a - 1); i <= std::min(gx - 1, a + 1) && free; ++i)
          for (int q = head[(std::size_t(k) * gy + j) * gx + i]; q >= 0; q = next[q]) {
            const double lim = r + rad[q];
            if ((p - pos[q]).squaredNorm() < lim * lim) { free = false; break; }
          }
    if (!free) continue;
    const std::size_t h = (std::size_t(c) * gy + b) * gx + a;
    next.push_back(head[h]);
    head[h] = int(pos.size());
    pos.push_back(p);
    rad.push_back(r);
  }
  // Added bottom-up (better memory order for the first list builds).
  std::vector<int> order(pos.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = int(i);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return pos[a].z() < pos[b].z(); });
  for (int i : order) w.add_particle(pos[i], rad[i], Vec3(0.0, 0.0, -0.2));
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
