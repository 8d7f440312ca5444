// tarsus fea (GENOME.json | --voxels V.json) [--load FX,FY,FZ] [--env E [--preset P]
//            [--fea-loads F.toml]] [--export-inp F.inp] [--material F.toml] [--solver METHOD] [--json]
// The structural screen of one leg (docs/fea.md): top face fixed, the load on the bottom
// face (or an environment's load case), failure loop, survives or the reason it does not.
#include <chrono>
#include <cmath>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "command.hpp"
#include "tarsus/core/error.hpp"
#include "tarsus/core/file_io.hpp"
#include "tarsus/env/registry.hpp"
#include "tarsus/fea/calculix.hpp"
#include "tarsus/fea/screen.hpp"
#include "tarsus/genome/genome_json.hpp"
#include "tarsus/shape/connectivity.hpp"
#include "tarsus/shape/voxel_json.hpp"
#include "tarsus/shape/voxelize.hpp"
#include "tarsus/sim/fea_loads.hpp"

namespace tarsus::cli {

namespace {

struct FeaOptions {
  std::string genome;
  std::string voxels;
  std::string load;
  std::string env;
  std::string preset;
  std::string fea_loads;
  std::string export_inp;
  std::string material;
  std::string solver = "matrix_free_two_level";
  bool json = false;
};

Vec3 parse_load(const std::string& s) {
  const auto v = parse_number_list(s);
  if (!v || v->size() != 3)
    throw InputError("--load", "", "'" + s + "' is not three finite numbers FX,FY,FZ (newtons)");
  return Vec3((*v)[0], (*v)[1], (*v)[2]);
}

// The environment preset's stored loads (`tarsus fea-loads` makes them), or a loads file.
fea::EnvironmentLoads environment_loads(const FeaOptions& o) {
  make_environment(o.env, {.material = o.preset, .material_source = "--preset"});  // known names
  return (o.fea_loads.empty() ? load_stored_fea_loads(o.env, o.preset)
                              : load_fea_loads_file(o.fea_loads, o.env))
      .loads;
}

void run_fea(const FeaOptions& o) {
  // 1. Inputs, all validated before anything is computed or written.
  if (o.genome.empty() == o.voxels.empty())
    throw InputError("fea", "", "give exactly one input: GENOME.json or --voxels V.json");
  if (o.load.empty() == o.env.empty())
    throw InputError("fea", "", "give exactly one load: --load FX,FY,FZ or --env E");
  if (o.env.empty() && !(o.preset.empty() && o.fea_loads.empty()))
    throw InputError(o.preset.empty() ? "--fea-loads" : "--preset", "", "only with --env E");
  const fea::SolverMethod method = fea::solver_method_from_string(o.solver, "--solver");
  const fea::Material material = o.material.empty() ? fea::pla() : fea::load_material(o.material);
  VoxelGrid grid;
  if (!o.voxels.empty()) {
    grid = voxel_grid_from_json(read_text_file(o.voxels), o.voxels);
  } else {
    grid = voxelize_raw(genome_from_json(read_text_file(o.genome), o.genome));
  }
  fea::LoadCase loads;
  if (!o.load.empty()) {
    loads.name = "--load";
    loads.bottom_force_n = parse_load(o.load);
  } else {
    loads = fea::load_case_from_environment(environment_loads(o), grid);
  }

  // 2. Screen.
  fea::ScreenOptions so;
  so.solver.method = method;
  so.solver.relative_tolerance = 1e-8;
  const auto t0 = std::chrono::steady_clock::now();
  const fea::ScreenResult r = fea::screen_leg(grid, material, loads, so);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  // 3. Outputs.
  if (!o.export_inp.empty()) {
    const VoxelGrid kept = keep_top_connected(grid);
    const fea::VoxelMesh mesh = fea::build_voxel_mesh(kept);
    write_file_atomic(o.export_inp,
                      fea::calculix_deck(mesh, fea::assemble_loads(loads, mesh, kept), material,
                                         o.genome.empty() ? o.voxels : o.genome));
  }
  if (o.json) {
    nlohmann::json j;
    j["survives"] = r.survives;
    j["reason"] = r.reason;
    j["max_displacement_m"] = r.max_displacement_m;
    j["max_von_mises_pa"] = r.max_von_mises_pa;
    j["tensile_strength_pa"] = material.tensile_strength_pa;
    j["failed_elements"] = r.failed_elements;
    j["failed_layer_range"] = r.failed_layer_min < 0 ? nlohmann::json(nullptr)
                                                     : nlohmann::json::array({r.failed_layer_min, r.failed_layer_max});
    j["input_voxels"] = r.input_voxels;
    j["floating_voxels_removed"] = r.floating_voxels_removed;
    j["detached_voxels"] = r.detached_voxels;
    j["elements"] = r.elements;
    j["nodes"] = r.nodes;
    j["rounds"] = r.rounds;
    j["solver"] = o.solver;
    j["solver_iterations"] = r.solver_iterations;
    j["time_s"] = seconds;
    print(j.dump(2) + "\n");
    return;
  }
  std::ostringstream s;
  s << "elements " << r.elements << ", nodes " << r.nodes << " (" << r.input_voxels
    << " voxels, " << r.floating_voxels_removed << " not connected to the top removed)\n"
    << "max_displacement_m " << r.max_displacement_m << "\n"
    << "max_von_mises_pa " << r.max_von_mises_pa << " (strength " << material.tensile_strength_pa << ")\n"
    << "failed_elements " << r.failed_elements;
  if (r.failed_layer_min >= 0) s << " in layers j = " << r.failed_layer_min << ".." << r.failed_layer_max;
  s << "\nsurvives " << (r.survives ? "yes" : "no") << "\n";
  if (!r.reason.empty()) s << "reason: " << r.reason << "\n";
  print(s.str());
}

void setup_fea(CLI::App& app) {
  auto opt = std::make_shared<FeaOptions>();
  CLI::App* sub = app.add_subcommand("fea", "Structural screen of one leg (voxel hexahedra, PLA)");
  sub->add_option("genome", opt->genome, "Genome JSON file ('-' reads stdin)")->type_name("GENOME.json");
  sub->add_option("--voxels", opt->voxels,
                  "Voxel JSON {\"dims\":[nx,ny,nz],\"voxel_size_m\":h,\"occupied\":[[i,j,k],...]}")
      ->type_name("V.json");
  sub->add_option("--load", opt->load,
                  "Force in newtons on the bottom face, split equally over its nodes")
      ->type_name("FX,FY,FZ");
  sub->add_option("--env", opt->env, "Use the environment's stored FEA loads (tarsus fea-loads)")
      ->type_name("E");
  sub->add_option("--preset", opt->preset, "With --env: the material preset (default: the model's)")
      ->type_name("P");
  sub->add_option("--fea-loads", opt->fea_loads, "With --env: a loads file instead of the preset's")
      ->type_name("F.toml");
  sub->add_option("--export-inp", opt->export_inp, "Write the model as a CalculiX deck")
      ->type_name("F.inp");
  sub->add_option("--material", opt->material, "Material TOML (default: PLA, configs/material/pla.toml)")
      ->type_name("F.toml");
  sub->add_option("--solver", opt->solver,
                  "matrix_free_two_level (default), matrix_free_jacobi, assembled_jacobi, assembled_ic, "
                  "direct_ldlt")
      ->type_name("METHOD");
  sub->add_flag("--json", opt->json, "Print a JSON object");
  sub->callback([opt] { run_fea(*opt); });
}

}  // namespace

TARSUS_COMMAND(25, setup_fea);

}  // namespace tarsus::cli
