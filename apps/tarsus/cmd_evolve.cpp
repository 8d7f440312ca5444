// tarsus evolve [--config F.toml] [--env E] [--generations N] [--population N] [--seed S]
//               [--threads T] [--out DIR] [--resume] [--mpi] [--json]
// One evolutionary run (DESIGN §2) into a run directory (DESIGN §7). Progress goes to
// stderr (a bar on a terminal, plain lines otherwise); the summary, or with --json one
// object {"generations": [{best, mean, worst, ...}], "best_genome": {...}, ...}, to stdout.
// With --mpi (under mpirun/srun) rank 0 runs the GA and the other ranks evaluate
// (run/mpi_evaluator.hpp); --threads is then the evaluation threads per worker rank.
#include <unistd.h>

#include <charconv>
#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>

#include "command.hpp"
#include "tarsus/core/error.hpp"
#include "tarsus/genome/genome_json.hpp"
#include "tarsus/run/objective.hpp"
#include "tarsus/run/progress.hpp"
#include "tarsus/run/run_directory.hpp"
#include "tarsus/run/runner.hpp"
#if TARSUS_HAVE_MPI
#include "tarsus/run/mpi_evaluator.hpp"
#endif

namespace tarsus::cli {

namespace {

struct EvolveOptions {
  std::string config, env, generations, population, seed, threads, out;
  bool resume = false;
  bool mpi = false;
  bool json = false;
};

long long parse_int(const std::string& flag, const std::string& text, long long lo, long long hi) {
  long long v = 0;
  const char* end = text.data() + text.size();
  const auto res = std::from_chars(text.data(), end, v);
  if (text.empty() || res.ec != std::errc() || res.ptr != end || v < lo || v > hi)
    throw InputError(flag, "", "value '" + text + "' is not an integer in [" + std::to_string(lo) +
                                   ", " + std::to_string(hi) + "]");
  return v;
}

nlohmann::json num(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

// Range-checks the config; a field set by a flag is reported under the flag's name.
void validate_with_flags(const run::RunConfig& c, const std::string& source, const EvolveOptions& o) {
  try {
    run::validate(c, source);
  } catch (const InputError& e) {
    const struct {
      const char* field;
      const char* flag;
      const std::string* value;
    } flags[] = {{"ga.population", "--population", &o.population},
                 {"ga.tournament_size", "--population", &o.population},
                 {"ga.generations", "--generations", &o.generations},
                 {"run.threads", "--threads", &o.threads}};
    for (const auto& f : flags)
      if (e.field() == f.field && !f.value->empty())
        throw InputError(f.flag, "", e.field() + " " + e.problem());
    throw;
  }
}

void run_evolve(const EvolveOptions& o) {
#if TARSUS_HAVE_MPI
  std::optional<run::MpiSession> mpi;
  if (o.mpi) {
    mpi.emplace();
    if (!mpi->is_root()) {
      run::mpi_worker_main(*mpi, o.threads.empty() ? 1 : static_cast<int>(parse_int("--threads", o.threads, 0, 4096)));
      return;
    }
  }
#else
  if (o.mpi) throw InputError("--mpi", "", "this build has no MPI (install libopenmpi-dev and configure with -DTARSUS_WITH_MPI=ON)");
#endif
  run::RunConfig c;
  std::string source = "defaults";
  std::optional<run::RunDirectory> dir;
  if (o.resume) {
    if (!o.config.empty())
      throw InputError("--config", "", "cannot be combined with --resume (the run's own config.toml is used)");
    if (o.out.empty()) throw InputError("--resume", "", "needs --out RUN_DIR, the run to continue");
    dir = run::RunDirectory{o.out};
    c = run::load_run_config(*dir, "--out");
    source = dir->config_path().string();
    auto same = [](const std::string& flag, const std::string& given, const std::string& saved) {
      if (!given.empty() && given != saved)
        throw InputError(flag, "", "cannot change on --resume: the run was started with " + saved);
    };
    same("--env", o.env, c.env);
    if (!o.seed.empty()) same("--seed", std::to_string(parse_int("--seed", o.seed, 0, INT64_MAX)), std::to_string(c.seed));
    if (!o.population.empty())
      same("--population", std::to_string(parse_int("--population", o.population, 0, INT32_MAX)),
           std::to_string(c.ga.population));
  } else {
    if (!o.config.empty()) {
      c = run::load_config(o.config);
      source = o.config;
    }
    if (!o.env.empty()) c.env = o.env;
    if (!o.seed.empty()) c.seed = static_cast<std::uint64_t>(parse_int("--seed", o.seed, 0, INT64_MAX));
    if (!o.population.empty())
      c.ga.population = static_cast<int>(parse_int("--population", o.population, 0, INT32_MAX));
    if (!o.out.empty()) c.out_dir = o.out;
  }
  // Allowed on resume too: more generations continue the same run; threads never change results.
  if (!o.generations.empty())
    c.ga.generations = static_cast<int>(parse_int("--generations", o.generations, 0, INT32_MAX));
  if (!o.threads.empty()) c.threads = static_cast<int>(parse_int("--threads", o.threads, 0, INT32_MAX));
  validate_with_flags(c, source, o);

  const run::ObjectiveEntry& entry =
      run::builtin_objectives().get(c.env, o.env.empty() ? source : "--env", o.env.empty() ? "run.env" : "");
  const run::ObjectiveFactory factory = entry.make(run::config_to_toml(c), source);

  if (dir) {
    run::save_run_config(*dir, c);
    run::ensure_legs_folder(*dir, c, "--out");
  } else {
    dir = run::create_run_directory(c.out_dir, c, o.out.empty() ? source : "--out");
  }
  run::ExperimentStore store(dir->store_path().string());
  store.set_meta("config_toml", run::config_to_toml(c));
  store.set_meta("kind", "evolve");  // for `tarsus status` (run/status.hpp)

  run::RunSpec spec;
  spec.key = {c.env, 0};
  spec.seed = c.seed;
  spec.ga = c.ga;
  if (c.legs != "none") {
    spec.legs_dir = dir->legs_path();
    spec.legs_format = c.legs_format;
  }
  run::ProgressPrinter progress(std::cerr, ::isatty(STDERR_FILENO) != 0);
  const run::ProgressFn on_generation = [&](const run::GenerationReport& r, int total) { progress(r, total); };
  run::RunResult result;
  int threads = 0;
#if TARSUS_HAVE_MPI
  if (mpi && mpi->size() > 1) {
    run::MpiPool pool(*mpi, run::config_to_toml(c), source, {c.env});
    const auto evaluator = pool.evaluator(0);
    pool.drive([&] { result = run::run_evolution(spec, store, *evaluator, on_generation); });
    threads = evaluator->threads();
  } else
#endif
  {
    run::Evaluator evaluator(factory, c.threads);
    result = run::run_evolution(spec, store, evaluator, on_generation);
    threads = evaluator.threads();
  }
  progress.finish();

  if (o.json) {
    nlohmann::json j;
    j["run_dir"] = dir->root.string();
    j["env"] = c.env;
    j["seed"] = c.seed;
    j["threads"] = threads;
    j["resumed"] = result.resumed;
    nlohmann::json gens = nlohmann::json::array();
    for (const auto& g : result.generations)
      gens.push_back({{"generation", g.generation}, {"best", num(g.best)}, {"mean", num(g.mean)},
                      {"worst", num(g.worst)}, {"stddev", num(g.stddev)}, {"n_valid", g.n_valid},
                      {"best_voxels", g.best_voxels}});
    j["generations"] = gens;
    j["best_fitness"] = num(result.best.record.fitness);
    j["best_birth"] = result.best.birth;
    j["best_genome"] = nlohmann::json::parse(genome_to_json(result.best.genome, -1));
    print(j.dump(2) + "\n");
  } else {
    std::ostringstream s;
    s << "evolved " << result.generations.size() - 1 << " generations in '" << c.env << "' (seed "
      << c.seed << (result.resumed ? ", resumed" : "") << ")\n";
    if (entry.is_environment == false) s << "note: '" << c.env << "' is a test/demo objective, not an environment\n";
    s << "best fitness " << format_number(result.best.record.fitness) << " (individual "
      << result.best.birth << ", generation " << result.best.generation << ")\n"
      << "run directory " << dir->root.string() << "\n";
    print(s.str());
  }
}

void setup_evolve(CLI::App& app) {
  auto o = std::make_shared<EvolveOptions>();
  CLI::App* sub = app.add_subcommand("evolve", "Evolve legs for one environment into a run directory");
  sub->add_option("--config", o->config, "Run configuration (TOML; see configs/default.toml)")->type_name("F.toml");
  sub->add_option("--env", o->env, "Environment (objective) name; default from the config: soil")->type_name("E");
  sub->add_option("--generations", o->generations, "Generations after the initial population (default 100)")->type_name("N");
  sub->add_option("--population", o->population, "Population size mu (default 20)")->type_name("N");
  sub->add_option("--seed", o->seed, "Random seed, 0 to 2^63-1 (default 1)")->type_name("S");
  sub->add_option("--threads", o->threads, "Evaluation threads, 0 = all cores (results do not depend on it)")->type_name("T");
  sub->add_option("--out", o->out, "Run directory (default runs/evolve)")->type_name("DIR");
  sub->add_flag("--resume", o->resume, "Continue the run in --out DIR where it stopped");
  sub->add_flag("--mpi", o->mpi, "Evaluate on MPI ranks (run under mpirun/srun; rank 0 runs the GA)");
  sub->add_flag("--json", o->json, "Print the result as one JSON object");
  sub->callback([o] { run_evolve(*o); });
}

}  // namespace

TARSUS_COMMAND(40, setup_evolve);

}  // namespace tarsus::cli
