// tarsus export RUN_DIR [--generation G] [--best] [--stl|--obj] [--bracket [--bracket-config F]]
//               [--voxels] [--svg] [--env E] [--repeat R] -o DIR
// Writes the population of a generation (default: the last one written) of each run in the
// store as printable meshes (millimetres) plus the genome JSON beside each, named
// <env>_r<repeat>_g<generation>_rank<k>.{stl|obj,json}. --best: only rank 0. --svg adds a
// picture of each leg (<stem>.svg: front and side views, titled with its fitness).
// --bracket adds the print-only mounting plate to each mesh file (as `tarsus shape
// --bracket`; dimensions from configs/bracket.toml's format, built-in by default). --voxels
// adds <stem>.voxels.json, the voxels the leg was evaluated with.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "command.hpp"
#include "tarsus/core/error.hpp"
#include "tarsus/core/file_io.hpp"
#include "tarsus/evo/selection.hpp"
#include "tarsus/genome/genome_json.hpp"
#include "tarsus/run/leg_export.hpp"
#include "tarsus/run/run_directory.hpp"
#include "tarsus/run/store.hpp"
#include "tarsus/shape/bracket.hpp"

namespace tarsus::cli {

namespace {

struct ExportOptions {
  std::string run_dir, out, env, bracket_config;
  int generation = -1, repeat = -1;
  bool best = false, stl = false, obj = false, svg = false, json = false, bracket = false, voxels = false;
};

void run_export(const ExportOptions& o) {
  namespace fs = std::filesystem;
  const run::RunDirectory dir{o.run_dir};
  if (!dir.has_store())
    throw InputError(o.run_dir, "", "is not a run directory (no experiment.sqlite)");
  if (o.stl && o.obj) throw InputError("--obj", "", "give either --stl or --obj, not both");
  const std::string format = o.obj ? "obj" : "stl";
  const std::optional<BracketParams> bracket = bracket_option(o.bracket, o.bracket_config);
  run::ExperimentStore store(dir.store_path().string(), run::Database::ReadOnly{});
  const run::ReadSnapshot snapshot(store.db());
  // Validate everything before writing anything.
  struct Job {
    run::RunKey key;
    int generation;
    std::vector<evo::Individual> pop;
  };
  std::vector<Job> jobs;
  for (const auto& key : store.runs()) {
    if (!o.env.empty() && key.env != o.env) continue;
    if (o.repeat >= 0 && key.repeat != o.repeat) continue;
    const auto last = store.last_generation(key);
    if (!last) continue;
    const int g = o.generation >= 0 ? o.generation : *last;
    if (g > *last)
      throw InputError("--generation", "", "value " + std::to_string(g) + " out of range [0, " +
                                               std::to_string(*last) + "] for " + key.env +
                                               " repeat " + std::to_string(key.repeat));
    auto pop = store.load_population(key, g);
    if (o.best && pop.size() > 1) pop.resize(1);
    jobs.push_back({key, g, std::move(pop)});
  }
  if (jobs.empty())
    throw InputError(o.env.empty() ? o.run_dir : "--env", "", "no stored run matches");
  std::error_code ec;
  fs::create_directories(o.out, ec);
  if (ec) throw InputError("-o", "", "cannot create '" + o.out + "': " + ec.message());
  nlohmann::json files = nlohmann::json::array();
  for (const auto& job : jobs)
    for (std::size_t k = 0; k < job.pop.size(); ++k) {
      const auto& ind = job.pop[k];
      const std::string stem = job.key.env + "_r" + std::to_string(job.key.repeat) + "_g" +
                               std::to_string(job.generation) + "_rank" + std::to_string(k);
      write_file_atomic(fs::path(o.out) / (stem + ".json"), genome_to_json(ind.genome));
      std::string title;
      if (o.svg) {
        std::ostringstream t;
        t << job.key.env << " r" << job.key.repeat << " g" << job.generation << " rank " << k;
        if (evo::is_valid(ind.record)) {
          char f[32];
          std::snprintf(f, sizeof f, "%.4g", ind.record.fitness);
          t << ": fitness " << f << " (" << ind.record.voxel_count << " voxels)";
        } else {
          t << ": rejected";
        }
        title = t.str();
      }
      // One surface for the mesh and its picture.
      run::LegFiles leg_files;
      leg_files.format = format;
      leg_files.voxels = o.voxels;
      if (o.svg) leg_files.svg_title = title;
      leg_files.bracket = bracket;
      const bool mesh = run::write_leg(fs::path(o.out) / stem, ind.genome, leg_files);
      files.push_back({{"stem", stem}, {"mesh", mesh}, {"svg", o.svg && mesh}, {"voxels", o.voxels && mesh},
                       {"valid", evo::is_valid(ind.record)},
                       {"fitness", evo::is_valid(ind.record) ? nlohmann::json(ind.record.fitness) : nlohmann::json(nullptr)}});
    }
  if (o.json) {
    print(nlohmann::json{{"out", o.out}, {"format", format}, {"bracket", o.bracket}, {"files", files}}.dump(2) +
          "\n");
  } else {
    std::ostringstream s;
    s << "exported " << files.size() << " legs (" << format << (o.bracket ? " with bracket" : "")
      << (o.svg ? " + svg" : "") << (o.voxels ? " + voxels" : "") << " + genome JSON) to "
      << o.out << "\n";
    print(s.str());
  }
}

void setup_export(CLI::App& app) {
  auto o = std::make_shared<ExportOptions>();
  CLI::App* sub = app.add_subcommand("export", "Write legs of a run as STL/OBJ meshes and genome JSON");
  sub->add_option("run_dir", o->run_dir, "Run directory")->required()->type_name("RUN_DIR");
  sub->add_option("--generation", o->generation, "Generation (default: the last one written)")
      ->type_name("G")->check(CLI::NonNegativeNumber);
  sub->add_flag("--best", o->best, "Only the best individual of the generation");
  sub->add_flag("--stl", o->stl, "STL meshes (default)");
  sub->add_flag("--obj", o->obj, "OBJ meshes");
  sub->add_flag("--bracket", o->bracket, "Add the mounting bracket plate to each mesh (print only; not simulated)");
  sub->add_option("--bracket-config", o->bracket_config,
                  "Bracket dimensions (TOML, see configs/bracket.toml); default: built-in")
      ->type_name("F.toml");
  sub->add_flag("--voxels", o->voxels,
                "Also each leg's voxels (<stem>.voxels.json), for evaluate --mesh F.stl --voxels F.voxels.json");
  sub->add_flag("--svg", o->svg, "Also a picture of each leg (front and side views, SVG; the leg alone)");
  sub->add_option("--env", o->env, "Only runs of this environment")->type_name("E");
  sub->add_option("--repeat", o->repeat, "Only this repeat")->type_name("R")->check(CLI::NonNegativeNumber);
  sub->add_option("-o,--out", o->out, "Output folder (created)")->required()->type_name("DIR");
  sub->add_flag("--json", o->json, "Print the list of files as JSON");
  sub->callback([o] { run_export(*o); });
}

}  // namespace

TARSUS_COMMAND(90, setup_export);

}  // namespace tarsus::cli
