// tarsus experiment F.toml [--threads T] [--out DIR] [--resume] [--mpi] [--json]
// Repeats × environments ([experiment] section) into one run directory; re-running the
// same command continues a killed experiment (finished runs are skipped; --resume says
// so explicitly, for batch scripts). With --mpi rank 0 drives every run at once and the
// other ranks evaluate from one shared queue (run/mpi_evaluator.hpp); --threads is then
// the evaluation threads per worker rank. Progress: one line per stored generation of each
// run on stderr ("gravel r3 generation 5/22 best … eta …"), and one line per finished run.
#include <cmath>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "command.hpp"
#include "tarsus/core/error.hpp"
#include "tarsus/run/experiment.hpp"
#include "tarsus/run/progress.hpp"
#if TARSUS_HAVE_MPI
#include <optional>

#include "tarsus/run/mpi_evaluator.hpp"
#endif

namespace tarsus::cli {

namespace {

struct ExperimentOptions {
  std::string config, out;
  int threads = -1;
  bool resume = false;
  bool mpi = false;
  bool json = false;
};

void run_experiment_cmd(const ExperimentOptions& o) {
#if TARSUS_HAVE_MPI
  std::optional<run::MpiSession> mpi;
  if (o.mpi) {
    mpi.emplace();
    if (!mpi->is_root()) {
      run::mpi_worker_main(*mpi, o.threads >= 0 ? o.threads : 1);
      return;
    }
  }
#else
  if (o.mpi) throw InputError("--mpi", "", "this build has no MPI (install libopenmpi-dev and configure with -DTARSUS_WITH_MPI=ON)");
#endif
  run::RunConfig c = run::load_config(o.config);
  if (!o.out.empty()) c.out_dir = o.out;
  if (o.threads >= 0) c.threads = o.threads;
  run::validate(c, o.config);
  for (const auto& env : c.environments)
    run::builtin_objectives().get(env, o.config, "experiment.environments");
  run::RunDirectory dir{c.out_dir};
  if (dir.has_store()) {
    // Resuming: the configuration must be the one the experiment started with, but for
    // the threads and where the directory is (one moved or copied elsewhere resumes with
    // --out).
    run::RunConfig saved = run::load_run_config(dir, "--out");
    run::RunConfig a = saved, b = c;
    a.threads = b.threads = 0;
    a.out_dir = b.out_dir = "";
    if (run::config_to_toml(a) != run::config_to_toml(b))
      throw InputError(o.config, "", "differs from the configuration of the experiment in '" +
                                         dir.root.string() +
                                         "' (config.toml there); use another [output] dir or --out");
    run::ensure_legs_folder(dir, c, "--out");
  } else {
    dir = run::create_run_directory(c.out_dir, c, o.out.empty() ? o.config : "--out");
  }
  const run::RunFinishedFn on_finished = [&](const run::ExperimentRunSummary& s) {
    std::cerr << s.key.env << " r" << s.key.repeat << (s.skipped ? " already done" : " done")
              << ": best " << format_number(s.best) << " after " << s.generations << " generations\n";
  };
  // Runs go on side by side, so plain lines (a redrawn bar would mix them), each with its
  // own ETA; calls are serialised by run_experiment.
  std::map<std::string, run::ProgressPrinter> printers;
  const run::RunGenerationFn on_generation = [&](const run::RunKey& k, const run::GenerationReport& r,
                                                 int total) {
    const std::string label = k.env + " r" + std::to_string(k.repeat);
    auto it = printers.try_emplace(label, std::cerr, false, label).first;
    it->second(r, total);
  };
  std::vector<run::ExperimentRunSummary> summaries;
#if TARSUS_HAVE_MPI
  if (mpi && mpi->size() > 1) {
    // One queue for every repeat x environment: all runs are driven at once.
    run::MpiPool pool(*mpi, run::config_to_toml(c), dir.config_path().string(), c.environments);
    run::ExperimentExecutor ex;
    ex.concurrent_runs = static_cast<int>(c.environments.size()) * c.repeats;
    ex.make_evaluator = [&](std::size_t e) { return pool.evaluator(e); };
    ex.serve = [&](const std::function<bool()>& finished) { pool.serve(finished); };
    summaries = run::run_experiment(c, dir, ex, on_finished, on_generation);
  } else
#endif
  {
    summaries = run::run_experiment(c, dir, c.threads, on_finished, on_generation);
  }
  if (o.json) {
    nlohmann::json runs = nlohmann::json::array();
    for (const auto& s : summaries)
      runs.push_back({{"env", s.key.env}, {"repeat", s.key.repeat}, {"seed", s.seed},
                      {"best", std::isfinite(s.best) ? nlohmann::json(s.best) : nlohmann::json(nullptr)},
                      {"generations", s.generations}, {"skipped", s.skipped}});
    print(nlohmann::json{{"run_dir", dir.root.string()}, {"runs", runs}}.dump(2) + "\n");
  } else {
    std::ostringstream s;
    s << summaries.size() << " runs (" << c.environments.size() << " environments x " << c.repeats
      << " repeats) in " << dir.root.string() << "\n";
    print(s.str());
  }
}

void setup_experiment(CLI::App& app) {
  auto o = std::make_shared<ExperimentOptions>();
  CLI::App* sub = app.add_subcommand("experiment", "Repeats x environments from a TOML file (resumable)");
  sub->add_option("config", o->config, "Experiment configuration (TOML; [experiment] section)")
      ->required()
      ->type_name("F.toml");
  sub->add_option("--threads", o->threads, "Total threads, 0 = all cores")->type_name("T")->check(CLI::Range(0, 4096));
  sub->add_option("--out", o->out, "Run directory (default: [output] dir)")->type_name("DIR");
  sub->add_flag("--resume", o->resume,
                 "Continue the experiment in its run directory, or start it (re-running does the same)");
  sub->add_flag("--mpi", o->mpi, "Evaluate on MPI ranks (run under mpirun/srun; rank 0 drives the runs)");
  sub->add_flag("--json", o->json, "Print a JSON summary");
  sub->callback([o] { run_experiment_cmd(*o); });
}

}  // namespace

TARSUS_COMMAND(50, setup_experiment);

}  // namespace tarsus::cli
