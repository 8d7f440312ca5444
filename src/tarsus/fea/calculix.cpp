#include "tarsus/fea/calculix.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>

namespace tarsus::fea {

namespace {
std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}
}  // namespace

std::string calculix_deck(const VoxelMesh& m, const Eigen::VectorXd& f, const Material& mat,
                          const std::string& title) {
  std::ostringstream s;
  s << "** tarsus voxel FEA model: " << title << "\n"
    << "** " << m.element_count() << " C3D8 elements, " << m.node_count()
    << " nodes, voxel " << num(m.h_m) << " m; SI units (m, N, Pa)\n";
  s << "*NODE, NSET=NALL\n";
  for (int n = 0; n < m.node_count(); ++n) {
    const Vec3 p = m.node_position_m(n);
    s << n + 1 << ", " << num(p.x()) << ", " << num(p.y()) << ", " << num(p.z()) << "\n";
  }
  s << "*ELEMENT, TYPE=C3D8, ELSET=EALL\n";
  for (int e = 0; e < m.element_count(); ++e) {
    s << e + 1;
    for (int node : m.element_nodes[e]) s << ", " << node + 1;
    s << "\n";
  }
  s << "*NSET, NSET=NFIXED\n";
  int on_line = 0;
  for (int n = 0; n < m.node_count(); ++n) {
    if (!m.fixed[n]) continue;
    s << n + 1 << (++on_line % 12 == 0 ? ",\n" : ", ");
  }
  s << "\n*BOUNDARY\nNFIXED, 1, 3\n";
  s << "*MATERIAL, NAME=" << (mat.name.empty() ? "MAT" : mat.name) << "\n"
    << "*ELASTIC\n" << num(mat.youngs_modulus_pa) << ", " << num(mat.poisson_ratio) << "\n"
    << "*DENSITY\n" << num(mat.density_kgpm3) << "\n"
    << "*SOLID SECTION, ELSET=EALL, MATERIAL=" << (mat.name.empty() ? "MAT" : mat.name) << "\n";
  s << "*STEP\n*STATIC\n*CLOAD\n";
  for (int n = 0; n < m.node_count(); ++n)
    for (int c = 0; c < 3; ++c) {
      const double v = f(3 * n + c);
      if (v != 0.0) s << n + 1 << ", " << c + 1 << ", " << num(v) << "\n";
    }
  s << "*NODE FILE\nU\n*EL FILE\nS\n*NODE PRINT, NSET=NALL\nU\n*END STEP\n";
  return s.str();
}

std::map<int, Vec3> parse_ccx_displacements(const std::string& dat) {
  std::map<int, Vec3> out;
  std::istringstream in(dat);
  std::string line;
  bool in_block = false, found = false;
  while (std::getline(in, line)) {
    if (line.find("displacements (vx,vy,vz)") != std::string::npos) {
      in_block = true;
      found = true;
      continue;
    }
    if (!in_block) continue;
    std::istringstream ls(line);
    int id = 0;
    double x = 0, y = 0, z = 0;
    if (ls >> id >> x >> y >> z) {
      out[id] = Vec3(x, y, z);
    } else if (line.find_first_not_of(" \t\r") != std::string::npos) {
      in_block = false;  // next block
    }
  }
  if (!found) throw std::runtime_error("ccx .dat output has no displacement block");
  return out;
}

bool calculix_available() {
  return std::system("command -v ccx >/dev/null 2>&1") == 0;
}

std::map<int, Vec3> run_calculix(const std::string& deck, const std::string& dir,
                                 const std::string& job) {
  namespace fs = std::filesystem;
  fs::create_directories(dir);
  {
    std::ofstream inp(fs::path(dir) / (job + ".inp"));
    inp << deck;
    if (!inp) throw std::runtime_error("cannot write " + (fs::path(dir) / (job + ".inp")).string());
  }
  const std::string cmd = "cd '" + dir + "' && ccx -i '" + job + "' > ccx.log 2>&1";
  const int rc = std::system(cmd.c_str());
  if (rc != 0) throw std::runtime_error("ccx failed (status " + std::to_string(rc) + "), see " +
                                        (fs::path(dir) / "ccx.log").string());
  std::ifstream dat(fs::path(dir) / (job + ".dat"));
  if (!dat) throw std::runtime_error("ccx wrote no .dat file in " + dir);
  const std::string text((std::istreambuf_iterator<char>(dat)), std::istreambuf_iterator<char>());
  return parse_ccx_displacements(text);
}

}  // namespace tarsus::fea
