// tarsus shape GENOME.json [--obj F] [--stl F] [--voxels F.json] [--bracket]
//              [--bracket-config F.toml] [--json]
// Genome → voxels → smoothed, decimated mesh (docs/geometry.md). Meshes are written in
// millimetres; '-' reads the genome from standard input. Every input is read and checked
// and every output computed before the first file is written.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "command.hpp"
#include "tarsus/core/error.hpp"
#include "tarsus/core/file_io.hpp"
#include "tarsus/genome/genome_json.hpp"
#include "tarsus/shape/bracket.hpp"
#include "tarsus/shape/voxel_json.hpp"
#include "tarsus/shape/mass_properties.hpp"
#include "tarsus/shape/mesh_io.hpp"
#include "tarsus/shape/surface.hpp"
#include "tarsus/shape/voxelize.hpp"

namespace tarsus::cli {

namespace {

struct ShapeOptions {
  std::string genome;
  std::string obj, stl, voxels, bracket_config;
  bool bracket = false;
  bool json = false;
};

nlohmann::json vec_json(const Vec3& v) { return {v.x(), v.y(), v.z()}; }
nlohmann::json mat_json(const Mat3& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (int r = 0; r < 3; ++r) rows.push_back({m(r, 0), m(r, 1), m(r, 2)});
  return rows;
}
nlohmann::json mass_json(const MassProperties& mp) {
  return {{"volume_m3", mp.volume_m3},
          {"mass_kg", mp.mass_kg},
          {"com_m", vec_json(mp.com_m)},
          {"inertia_kgm2", mat_json(mp.inertia_kgm2)}};
}

// Refuses an output whose folder is missing or that names the same file twice.
void check_outputs(const std::vector<std::pair<std::string, std::string>>& outputs) {
  std::set<std::string> seen;
  for (const auto& [flag, path] : outputs) {
    if (path.empty()) continue;
    namespace fs = std::filesystem;
    const fs::path p(path);
    const fs::path parent = p.has_parent_path() ? p.parent_path() : fs::path(".");
    std::error_code ec;
    if (!fs::is_directory(parent, ec))
      throw InputError(flag, "", "output folder '" + parent.string() + "' of '" + path + "' does not exist");
    if (fs::is_directory(p, ec)) throw InputError(flag, "", "'" + path + "' is a directory");
    const std::string key = fs::weakly_canonical(p, ec).string();
    if (!seen.insert(key).second) throw InputError(flag, "", "'" + path + "' is already another output");
  }
}

void run_shape(const ShapeOptions& o) {
  // 1. Inputs.
  const std::string source = o.genome == "-" ? "<stdin>" : o.genome;
  const Genome genome = genome_from_json(read_text_file(o.genome), source);
  const std::optional<BracketParams> bracket = bracket_option(o.bracket, o.bracket_config);
  check_outputs({{"--obj", o.obj}, {"--stl", o.stl}, {"--voxels", o.voxels}});

  // 2. Everything computed.
  const VoxelizeResult vox = voxelize(genome);
  const SurfaceResult surf = build_surface(vox.grid);
  const MassProperties mp_vox = mass_properties(vox.grid);
  const MassProperties mp_mesh = mass_properties(surf.mesh);
  const TriangleMesh print_mesh = bracket ? with_bracket(surf.mesh, *bracket, vox.grid) : surf.mesh;
  std::string obj_text, stl_bytes, vox_text;
  if (!o.obj.empty()) obj_text = mesh_to_obj(print_mesh);
  if (!o.stl.empty()) stl_bytes = mesh_to_stl(print_mesh);
  if (!o.voxels.empty()) vox_text = voxel_grid_to_json(vox.grid);

  // 3. Files.
  if (!o.obj.empty()) write_file_atomic(o.obj, obj_text);
  if (!o.stl.empty()) write_file_atomic(o.stl, stl_bytes);
  if (!o.voxels.empty()) write_file_atomic(o.voxels, vox_text);

  // 4. Report. Mass properties from the voxels are the reference (DESIGN §3); those of
  // the smoothed mesh are reported beside them.
  if (o.json) {
    nlohmann::json j = {
        {"genome", source},
        {"splines", genome.splines.size()},
        {"voxels", vox.grid.count()},
        {"occupancy_percent", vox.grid.occupancy_percent()},
        {"connectivity",
         {{"components", vox.raw.component_count},
          {"raw_voxels", vox.raw_voxels},
          {"dropped_floating_voxels", vox.dropped_voxels},
          {"top_connected_to_bottom", vox.top_connected_to_bottom}}},
        {"faces",
         {{"before_decimation", surf.faces_before_decimation},
          {"after_decimation", surf.faces_after_decimation},
          {"written", print_mesh.face_count()}}},
        {"volume_m3", mp_vox.volume_m3},
        {"mass_kg", mp_vox.mass_kg},
        {"com_m", vec_json(mp_vox.com_m)},
        {"inertia_kgm2", mat_json(mp_vox.inertia_kgm2)},
        {"density_kg_m3", kPlaDensityKgM3},
        {"mesh_mass_properties", mass_json(mp_mesh)},
        {"bracket", o.bracket},
        {"files", {{"obj", o.obj}, {"stl", o.stl}, {"voxels", o.voxels}}},
        {"mesh_unit", "mm"}};
    print(j.dump(2) + "\n");
    return;
  }
  std::ostringstream s;
  s.precision(4);
  s << "genome     " << source << " (" << genome.splines.size() << " splines)\n"
    << "voxels     " << vox.grid.count() << " of " << vox.grid.size() << " (δ = "
    << vox.grid.occupancy_percent() << " %), " << vox.dropped_voxels
    << " floating voxels dropped from " << vox.raw.component_count << " component(s)\n"
    << "spans      " << (vox.top_connected_to_bottom ? "top to bottom: yes" : "top to bottom: NO (would be rejected)")
    << "\n"
    << "mesh       " << surf.faces_before_decimation << " faces → " << surf.faces_after_decimation
    << " after decimation" << (o.bracket ? " (+ bracket plate)" : "") << "\n"
    << "mass       " << mp_vox.mass_kg * 1e3 << " g (voxels), " << mp_mesh.mass_kg * 1e3
    << " g (smoothed mesh), PLA " << kPlaDensityKgM3 << " kg/m³\n"
    << "com        (" << mp_vox.com_m.x() * 1e3 << ", " << mp_vox.com_m.y() * 1e3 << ", "
    << mp_vox.com_m.z() * 1e3 << ") mm, grid frame\n";
  for (const auto& [what, path] : {std::pair<const char*, const std::string&>{"obj", o.obj},
                                   {"stl", o.stl}, {"voxels", o.voxels}})
    if (!path.empty()) s << "wrote      " << path << " (" << what << (std::string(what) == "voxels" ? ")\n" : ", mm)\n");
  print(s.str());
}

void setup(CLI::App& app) {
  auto opt = std::make_shared<ShapeOptions>();
  CLI::App* cmd = app.add_subcommand("shape", "Genome → voxels → smoothed, decimated mesh (OBJ/STL in mm)");
  cmd->add_option("genome", opt->genome, "genome JSON file ('-' reads standard input)")->required();
  cmd->add_option("--obj", opt->obj, "write the mesh as Wavefront OBJ (millimetres)");
  cmd->add_option("--stl", opt->stl, "write the mesh as binary STL (millimetres)");
  cmd->add_option("--voxels", opt->voxels, "write the occupied voxels as JSON");
  cmd->add_flag("--bracket", opt->bracket, "add the mounting bracket plate (print export only)");
  cmd->add_option("--bracket-config", opt->bracket_config,
                  "bracket dimensions (TOML, see configs/bracket.toml); default: built-in");
  cmd->add_flag("--json", opt->json, "print a JSON object instead of the summary");
  cmd->callback([opt] { run_shape(*opt); });
}

}  // namespace

TARSUS_COMMAND(20, setup);

}  // namespace tarsus::cli
