#include "tarsus/shape/mesh_io.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>
#include <sstream>

#include "tarsus/core/error.hpp"
#include "tarsus/core/file_io.hpp"

namespace tarsus {

namespace {

void put_u32(std::string& s, std::uint32_t v) {
  for (int b = 0; b < 4; ++b) s.push_back(static_cast<char>((v >> (8 * b)) & 0xffu));
}
void put_f32(std::string& s, float f) {
  std::uint32_t u = 0;
  std::memcpy(&u, &f, 4);
  put_u32(s, u);
}
std::uint32_t get_u32(const std::string& s, std::size_t at) {
  std::uint32_t v = 0;
  for (int b = 0; b < 4; ++b)
    v |= static_cast<std::uint32_t>(static_cast<unsigned char>(s[at + b])) << (8 * b);
  return v;
}
float get_f32(const std::string& s, std::size_t at) {
  const std::uint32_t u = get_u32(s, at);
  float f = 0;
  std::memcpy(&f, &u, 4);
  return f;
}

const char* unit_name(double unit_per_m) {
  if (unit_per_m == 1000.0) return "millimetres";
  if (unit_per_m == 1.0) return "metres";
  if (unit_per_m == 100.0) return "centimetres";
  return nullptr;
}

// Merges vertices with bit-identical coordinates.
struct VertexMerger {
  std::map<std::array<double, 3>, int> index;
  TriangleMesh* mesh;
  int add(const Vec3& p) {
    auto [it, fresh] = index.try_emplace({p.x(), p.y(), p.z()}, static_cast<int>(mesh->vertices.size()));
    if (fresh) mesh->vertices.push_back(p);
    return it->second;
  }
};

void check_finite(const Vec3& p, const std::string& source, const std::string& where) {
  if (!p.allFinite()) throw InputError(source, where, "non-finite vertex coordinate");
}

}  // namespace

std::string mesh_to_obj(const TriangleMesh& m, double unit_per_m) {
  std::ostringstream out;
  out.precision(9);
  out << "# tarsus leg mesh\n";
  if (const char* u = unit_name(unit_per_m))
    out << "# units: " << u << "\n";
  else
    out << "# units: " << unit_per_m << " per metre\n";
  out << "# frame: voxel-grid frame, y along the leg (y = 0 top face), CCW outward faces\n";
  out << "# vertices " << m.vertices.size() << " faces " << m.triangles.size() << "\n";
  for (const Vec3& p : m.vertices)
    out << "v " << p.x() * unit_per_m << ' ' << p.y() * unit_per_m << ' ' << p.z() * unit_per_m << '\n';
  for (const auto& t : m.triangles) out << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << '\n';
  return out.str();
}

std::string mesh_to_stl(const TriangleMesh& m, double unit_per_m) {
  std::string s;
  s.reserve(84 + 50 * m.triangles.size());
  std::string header = "tarsus leg mesh, units: ";
  const char* u = unit_name(unit_per_m);
  header += u ? u : "custom";
  header.resize(80, ' ');
  s += header;
  put_u32(s, static_cast<std::uint32_t>(m.triangles.size()));
  for (const auto& t : m.triangles) {
    const Vec3 a = m.vertices[t[0]] * unit_per_m;
    const Vec3 b = m.vertices[t[1]] * unit_per_m;
    const Vec3 c = m.vertices[t[2]] * unit_per_m;
    Vec3 n = (b - a).cross(c - a);
    const double len = n.norm();
    n = len > 0.0 ? Vec3(n / len) : Vec3::Zero();
    for (int q = 0; q < 3; ++q) put_f32(s, static_cast<float>(n[q]));
    for (const Vec3* p : {&a, &b, &c})
      for (int q = 0; q < 3; ++q) put_f32(s, static_cast<float>((*p)[q]));
    s.push_back('\0');
    s.push_back('\0');
  }
  return s;
}

void write_obj(const std::filesystem::path& path, const TriangleMesh& mesh, double unit_per_m) {
  write_file_atomic(path, mesh_to_obj(mesh, unit_per_m));
}
void write_stl(const std::filesystem::path& path, const TriangleMesh& mesh, double unit_per_m) {
  write_file_atomic(path, mesh_to_stl(mesh, unit_per_m));
}

TriangleMesh mesh_from_obj(const std::string& text, const std::string& source, double unit_per_m) {
  TriangleMesh m;
  std::istringstream in(text);
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    const std::string where = "line " + std::to_string(line_no);
    std::istringstream ls(line);
    std::string tag;
    if (!(ls >> tag)) continue;
    if (tag == "v") {
      Vec3 p;
      if (!(ls >> p.x() >> p.y() >> p.z())) throw InputError(source, where, "vertex needs three numbers");
      check_finite(p, source, where);
      m.vertices.push_back(p / unit_per_m);
    } else if (tag == "f") {
      std::vector<int> idx;
      std::string tok;
      while (ls >> tok) {
        const std::string first = tok.substr(0, tok.find('/'));
        long v = 0;
        try {
          std::size_t used = 0;
          v = std::stol(first, &used);
          if (used != first.size()) throw std::invalid_argument(first);
        } catch (const std::exception&) {
          throw InputError(source, where, "bad face index '" + tok + "'");
        }
        const long nv = static_cast<long>(m.vertices.size());
        const long zero_based = v < 0 ? nv + v : v - 1;
        if (v == 0 || zero_based < 0 || zero_based >= nv)
          throw InputError(source, where,
                           "face index " + std::to_string(v) + " out of range [1, " + std::to_string(nv) + "]");
        idx.push_back(static_cast<int>(zero_based));
      }
      if (idx.size() < 3) throw InputError(source, where, "face needs at least 3 vertices");
      for (std::size_t q = 1; q + 1 < idx.size(); ++q) m.triangles.push_back({idx[0], idx[q], idx[q + 1]});
    }
  }
  if (m.triangles.empty()) throw InputError(source, "", "no faces found");
  return m;
}

TriangleMesh mesh_from_stl(const std::string& bytes, const std::string& source, double unit_per_m) {
  TriangleMesh m;
  VertexMerger merge{{}, &m};
  const bool binary_size_ok =
      bytes.size() >= 84 && bytes.size() == 84 + 50ull * get_u32(bytes, 80);
  const bool looks_ascii = bytes.compare(0, 5, "solid") == 0;
  if (binary_size_ok) {
    const std::uint32_t n = get_u32(bytes, 80);
    for (std::uint32_t f = 0; f < n; ++f) {
      const std::size_t at = 84 + 50ull * f + 12;
      std::array<int, 3> t{};
      for (int c = 0; c < 3; ++c) {
        const Vec3 p(get_f32(bytes, at + 12 * c), get_f32(bytes, at + 12 * c + 4),
                     get_f32(bytes, at + 12 * c + 8));
        check_finite(p, source, "facet " + std::to_string(f));
        t[c] = merge.add(p / unit_per_m);
      }
      m.triangles.push_back(t);
    }
  } else if (looks_ascii) {
    std::istringstream in(bytes);
    std::string tok;
    std::vector<int> facet;
    int facet_no = 0;
    while (in >> tok) {
      if (tok == "vertex") {
        Vec3 p;
        if (!(in >> p.x() >> p.y() >> p.z()))
          throw InputError(source, "facet " + std::to_string(facet_no), "vertex needs three numbers");
        check_finite(p, source, "facet " + std::to_string(facet_no));
        facet.push_back(merge.add(p / unit_per_m));
      } else if (tok == "endfacet") {
        if (facet.size() != 3)
          throw InputError(source, "facet " + std::to_string(facet_no),
                           "has " + std::to_string(facet.size()) + " vertices, expected 3");
        m.triangles.push_back({facet[0], facet[1], facet[2]});
        facet.clear();
        ++facet_no;
      }
    }
  } else {
    throw InputError(source, "", "not an STL file (size " + std::to_string(bytes.size()) +
                                     " bytes matches no binary STL and it does not start with 'solid')");
  }
  if (m.triangles.empty()) throw InputError(source, "", "no facets found");
  return m;
}

TriangleMesh read_mesh_file(const std::string& path, double unit_per_m) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  const std::string data = read_text_file(path);
  if (ext == ".obj") return mesh_from_obj(data, path, unit_per_m);
  if (ext == ".stl") return mesh_from_stl(data, path, unit_per_m);
  throw InputError(path, "", "unknown mesh extension '" + ext + "', expected .obj or .stl");
}

}  // namespace tarsus
