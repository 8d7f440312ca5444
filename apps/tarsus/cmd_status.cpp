// tarsus status RUN_DIR [--json]
// How far an experiment or evolve run has got (run/status.hpp): each run's generation and
// stored evaluations, each environment's time per evaluation, and the time left. Opens
// the store read-only: safe beside the run that writes it.
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "command.hpp"
#include "tarsus/run/status.hpp"

namespace tarsus::cli {

namespace {

struct StatusOptions {
  std::string run_dir;
  bool json = false;
};

nlohmann::json optional_json(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

nlohmann::json to_json(const run::ExperimentProgress& p) {
  nlohmann::json runs = nlohmann::json::array(), envs = nlohmann::json::array();
  for (const auto& r : p.runs)
    runs.push_back({{"env", r.key.env},
                    {"repeat", r.key.repeat},
                    {"state", r.state},
                    {"generation", r.generation >= 0 ? nlohmann::json(r.generation) : nlohmann::json(nullptr)},
                    {"generations_target", r.generations_target},
                    {"evaluations", r.evaluations},
                    {"pending", r.pending},
                    {"planned", r.planned},
                    {"best", optional_json(r.best)},
                    {"wall_s", r.wall_s},
                    {"remaining_s", optional_json(r.remaining_s)}});
  for (const auto& e : p.environments)
    envs.push_back({{"env", e.env},
                    {"runs", e.runs},
                    {"evaluations", e.evaluations},
                    {"pending", e.pending},
                    {"planned", e.planned},
                    {"wall_per_evaluation_s", optional_json(e.wall_per_evaluation_s)},
                    {"wall_per_evaluation_from", !e.wall_per_evaluation_s ? nlohmann::json(nullptr)
                                                 : e.provisional ? nlohmann::json("pending")
                                                                 : nlohmann::json("generations")},
                    {"cpu_per_evaluation_s", optional_json(e.cpu_per_evaluation_s)},
                    {"cpu_evaluations", e.cpu_from},
                    {"estimate_from", e.cpu_per_evaluation_s   ? nlohmann::json("processor")
                                      : e.wall_per_evaluation_s ? nlohmann::json("wall")
                                                                : nlohmann::json(nullptr)},
                    {"remaining_run_time_s", optional_json(e.remaining_s)}});
  return {{"kind", p.experiment ? "experiment" : "evolve"},
          {"runs", runs},
          {"environments", envs},
          {"evaluations", p.evaluations},
          {"pending", p.pending},
          {"planned", p.planned},
          {"runs_at_once", p.runs_at_once},
          {"remaining_s", optional_json(p.remaining_s)},
          {"remaining_measured_s", p.remaining_measured_s},
          {"seconds_since_last_write", optional_json(p.seconds_since_last_write)}};
}

void setup_status(CLI::App& app) {
  auto o = std::make_shared<StatusOptions>();
  CLI::App* sub = app.add_subcommand(
      "status", "How far a run directory has got: generations, evaluations, time per evaluation, time left");
  sub->add_option("run_dir", o->run_dir, "Run directory (an experiment's or an evolve run's)")
      ->required()->type_name("RUN_DIR");
  sub->add_flag("--json", o->json, "Print the progress as one JSON object");
  sub->callback([o] {
    const auto p = run::experiment_progress(run::RunDirectory{o->run_dir}, "RUN_DIR");
    print(o->json ? to_json(p).dump(2) + "\n" : run::to_text(p, o->run_dir));
  });
}

}  // namespace

TARSUS_COMMAND(55, setup_status);

}  // namespace tarsus::cli
