#include "tarsus/run/status.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>
#include <thread>

#include "tarsus/core/error.hpp"
#include "tarsus/run/progress.hpp"

namespace tarsus::run {

namespace {

namespace fs = std::filesystem;

// Seconds since the newest of the store's files (the database and its write-ahead log) was
// written.
std::optional<double> store_age_s(const RunDirectory& dir) {
  std::optional<fs::file_time_type> newest;
  for (const fs::path& p : {dir.store_path(), fs::path(dir.store_path().string() + "-wal")}) {
    std::error_code ec;
    const auto t = fs::last_write_time(p, ec);
    if (!ec && (!newest || t > *newest)) newest = t;
  }
  if (!newest) return std::nullopt;
  return std::max(0.0, std::chrono::duration<double>(fs::file_time_type::clock::now() - *newest).count());
}

int count(Database& db, const std::string& table, const RunKey& k) {
  Statement s = db.prepare("SELECT count(*) FROM " + table + " WHERE env = ? AND repeat = ?");
  s.bind(1, k.env).bind(2, k.repeat);
  return s.step() ? static_cast<int>(s.column_int(0)) : 0;
}

}  // namespace

ExperimentProgress experiment_progress(const RunDirectory& dir, const std::string& flag, int cores) {
  if (!dir.has_store())
    throw InputError(flag, dir.root.string(), "is not a run directory (no experiment.sqlite)");
  const RunConfig config = load_run_config(dir, flag);
  Database db(dir.store_path().string(), Database::ReadOnly{});
  const ReadSnapshot snapshot(db);  // pending rows and their generation counted once

  // The runs the store has begun, with their targets and states.
  struct Begun {
    int target;
    std::string status;
  };
  std::map<std::pair<std::string, int>, Begun> begun;
  {
    Statement s = db.prepare("SELECT env, repeat, generations_target, status FROM runs");
    while (s.step())
      begun[{s.column_text(0), static_cast<int>(s.column_int(1))}] = {static_cast<int>(s.column_int(2)),
                                                                      s.column_text(3)};
  }
  ExperimentProgress p;
  std::optional<std::string> kind;
  {
    Statement s = db.prepare("SELECT value FROM meta WHERE key = 'kind'");
    if (s.step()) kind = s.column_text(0);
  }
  if (kind) {
    p.experiment = *kind == "experiment";
  } else {  // stores written before the kind was recorded
    p.experiment = begun.size() > 1 ||
                   (begun.size() == 1 && begun.begin()->first != std::make_pair(config.env, 0));
  }
  std::vector<RunKey> keys;
  if (p.experiment) {
    for (const auto& env : config.environments)
      for (int r = 0; r < config.repeats; ++r) keys.push_back({env, r});
  }
  for (const auto& [k, b] : begun)  // runs outside the config's plan (none normally)
    if (std::find(keys.begin(), keys.end(), RunKey{k.first, k.second}) == keys.end())
      keys.push_back({k.first, k.second});

  std::map<std::string, EnvironmentProgress> envs;
  std::map<std::string, double> wall;  // of each environment's stored generations
  std::vector<std::string> env_order;
  for (const RunKey& k : keys) {
    RunProgress r;
    r.key = k;
    const auto it = begun.find({k.env, k.repeat});
    r.generations_target = it != begun.end() ? it->second.target : config.generations_for(k.env);
    r.state = it == begun.end() ? "waiting" : (it->second.status == "done" ? "done" : "started");
    r.planned = config.ga.population + r.generations_target * config.ga.children;
    if (it != begun.end()) {
      Statement s = db.prepare(
          "SELECT max(generation), sum(wall_s) FROM generations WHERE env = ? AND repeat = ?");
      s.bind(1, k.env).bind(2, k.repeat);
      if (s.step() && !s.column_is_null(0)) {
        r.generation = static_cast<int>(s.column_int(0));
        r.wall_s = s.column_is_null(1) ? 0.0 : s.column_double(1);
      }
      if (r.generation >= 0) {
        Statement b = db.prepare(
            "SELECT best FROM generations WHERE env = ? AND repeat = ? AND generation = ?");
        b.bind(1, k.env).bind(2, k.repeat).bind(3, r.generation);
        if (b.step() && !b.column_is_null(0)) r.best = b.column_double(0);
      }
      r.evaluations = count(db, "individuals", k);
      r.pending = count(db, "pending", k);
    }
    if (!envs.count(k.env)) env_order.push_back(k.env);
    EnvironmentProgress& e = envs[k.env];
    e.env = k.env;
    ++e.runs;
    e.evaluations += r.evaluations;
    e.pending += r.pending;
    e.planned += r.planned;
    wall[k.env] += r.wall_s;
    p.runs.push_back(r);
  }
  if (cores <= 0) cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int threads = config.threads > 0 ? config.threads : cores;
  p.runs_at_once = p.experiment ? std::max(1, std::min(threads, static_cast<int>(p.runs.size()))) : 1;
  // Evaluations of one run in flight at once (run/experiment.cpp).
  const int per_run = std::max(1, threads / p.runs_at_once);
  // Time per evaluation in each environment, from its stored generations; before the
  // first one, from the times of its pending evaluations (NULL in older stores).
  const bool pending_times = db.has_column("pending", "time_sim_s");
  for (auto& [name, e] : envs) {
    if (e.evaluations > 0 && wall[name] > 0.0) {
      e.wall_per_evaluation_s = wall[name] / e.evaluations;
    } else if (e.pending > 0 && pending_times) {
      Statement s = db.prepare(
          "SELECT count(time_shape_s + time_fea_s + time_sim_s), avg(time_shape_s + time_fea_s + "
          "time_sim_s) FROM pending WHERE env = ?");
      s.bind(1, name);
      if (s.step() && s.column_int(0) > 0 && !s.column_is_null(1) && s.column_double(1) > 0.0) {
        e.wall_per_evaluation_s = s.column_double(1) / per_run;
        e.provisional = true;
        e.provisional_from = static_cast<int>(s.column_int(0));
      }
    }
    // Processor times: of the computed evaluations stored, and of the pending ones.
    // (e.evaluations already counts its stored individuals, cache hits included.)
    int n = 0, cached = 0;
    double sum = 0.0;
    if (db.has_column("individuals", "time_cpu_s")) {
      Statement s = db.prepare(
          "SELECT count(CASE WHEN from_cache = 0 AND time_cpu_s > 0 THEN 1 END), "
          "total(CASE WHEN from_cache = 0 AND time_cpu_s > 0 THEN time_cpu_s END), total(from_cache) "
          "FROM individuals WHERE env = ?");
      s.bind(1, name);
      if (s.step()) {
        n += static_cast<int>(s.column_int(0));
        sum += s.column_double(1);
        cached = static_cast<int>(s.column_double(2));
      }
    }
    if (db.has_column("pending", "time_cpu_s")) {
      Statement s = db.prepare("SELECT count(time_cpu_s), total(time_cpu_s) FROM pending WHERE env = ? AND time_cpu_s > 0");
      s.bind(1, name);
      if (s.step()) {
        n += static_cast<int>(s.column_int(0));
        sum += s.column_double(1);
      }
    }
    e.cpu_from = n;
    // Only where they are most of its computed evaluations: in a store an older build began,
    // the timed ones are the latest and need not be typical (the legs of late generations).
    const int computed_rows = e.evaluations - cached + e.pending;
    if (n >= kMinProcessorTimes && 2 * n >= computed_rows) {
      const double computed = e.evaluations > 0 ? 1.0 - static_cast<double>(cached) / e.evaluations : 1.0;
      e.cpu_per_evaluation_s = sum / n * computed / per_run;
    }
  }
  bool known = true;
  double left = 0.0;
  for (RunProgress& r : p.runs) {
    EnvironmentProgress& e = envs[r.key.env];
    if (r.state == "done") {
      r.remaining_s = 0.0;
    } else if (const auto per = e.per_evaluation_s()) {
      r.remaining_s = std::max(0, r.planned - r.evaluations - r.pending) * *per;
    }
    if (r.remaining_s) {
      e.remaining_s = e.remaining_s.value_or(0.0) + *r.remaining_s;
      left += *r.remaining_s;
    } else {
      known = false;
    }
  }
  for (const auto& name : env_order) p.environments.push_back(envs[name]);
  for (const auto& e : p.environments) {
    p.evaluations += e.evaluations;
    p.pending += e.pending;
    p.planned += e.planned;
  }
  p.remaining_measured_s = left / p.runs_at_once;
  if (known) p.remaining_s = p.remaining_measured_s;
  p.seconds_since_last_write = store_age_s(dir);
  return p;
}

std::string to_text(const ExperimentProgress& p, const std::string& dir_label) {
  std::ostringstream o;
  char buf[256];
  o << dir_label << ": " << (p.experiment ? "experiment, " : "evolve run, ") << p.runs.size()
    << (p.runs.size() == 1 ? " run" : " runs");
  if (p.experiment) o << ", " << p.runs_at_once << " at a time";
  if (p.seconds_since_last_write)
    o << "; last write " << format_duration(*p.seconds_since_last_write) << " ago";
  o << "\n";
  std::snprintf(buf, sizeof buf, "  %-16s %-8s %-11s %-17s %s\n", "run", "state", "generation",
                "evaluations", "best");
  o << buf;
  for (const RunProgress& r : p.runs) {
    const std::string name = r.key.env + " r" + std::to_string(r.key.repeat);
    const std::string gen = r.generation >= 0 ? std::to_string(r.generation) + "/" +
                                                    std::to_string(r.generations_target)
                                              : "-";
    std::string ev = std::to_string(r.evaluations);
    if (r.pending > 0) ev += "+" + std::to_string(r.pending);
    ev += "/" + std::to_string(r.planned);
    char best[32] = "-";
    if (r.best) std::snprintf(best, sizeof best, "%.6g", *r.best);
    std::snprintf(buf, sizeof buf, "  %-16s %-8s %-11s %-17s %s\n", name.c_str(), r.state.c_str(),
                  gen.c_str(), ev.c_str(), best);
    o << buf;
  }
  o << "  (evaluations: of the stored generations + of the next one stored so far / planned)\n";
  std::snprintf(buf, sizeof buf, "  %-16s %-17s %-15s %s\n", "environment", "evaluations",
                "per evaluation", "left (run time)");
  o << buf;
  std::string footnote;
  for (const EnvironmentProgress& e : p.environments) {
    std::string ev = std::to_string(e.evaluations + e.pending) + "/" + std::to_string(e.planned);
    std::string per = "-";
    auto seconds = [](double t) {
      char v[32];
      if (t < 60.0)
        std::snprintf(v, sizeof v, "%.1f s", t);
      else
        std::snprintf(v, sizeof v, "%s", format_duration(t).c_str());
      return std::string(v);
    };
    if (e.cpu_per_evaluation_s) {
      per = seconds(*e.cpu_per_evaluation_s) + " cpu";
      footnote += "  cpu " + e.env + ": from the processor time of its " + std::to_string(e.cpu_from) +
                  " computed evaluations that carry one" +
                  (e.wall_per_evaluation_s ? "; the wall time of its stored generations gives " +
                                                 seconds(*e.wall_per_evaluation_s)
                                           : std::string()) +
                  "\n";
    } else if (e.wall_per_evaluation_s) {
      per = seconds(*e.wall_per_evaluation_s);
      if (e.provisional) {
        per += "*";
        footnote += "  * " + e.env + ": " +
                    (e.provisional_from == 1
                         ? std::string("the time of its one evaluation stored so far")
                         : "the mean of its " + std::to_string(e.provisional_from) +
                               " evaluations stored so far") +
                    " (wall time, slowed by whatever else runs), no generation of it stored yet\n";
      }
    }
    std::string left;
    if (e.evaluations + e.pending >= e.planned && e.remaining_s && *e.remaining_s == 0.0)
      left = "done";
    else if (e.remaining_s)
      left = "~" + format_duration(*e.remaining_s);
    else if (e.evaluations + e.pending == 0)
      left = "no estimate before its first evaluation";
    else  // evaluations without times (pending rows of an older build, or untimed ones)
      left = "no estimate before its first generation (its evaluations so far carry no times)";
    std::snprintf(buf, sizeof buf, "  %-16s %-17s %-15s %s\n", e.env.c_str(), ev.c_str(), per.c_str(),
                  left.c_str());
    o << buf;
  }
  o << footnote;
  o << "  (per evaluation: the wall time of its stored generations per individual, at the experiment's\n"
       "   concurrency; time the machine gave to other work in those generations is counted in it;\n"
       "   cpu: where " << kMinProcessorTimes << " or more evaluations, and most of them, carry their processor\n"
       "   time, from that, which does not count it)\n";
  const int done = p.evaluations + p.pending;
  std::snprintf(buf, sizeof buf, "%d of %d evaluations (%.0f %%)", done, p.planned,
                p.planned > 0 ? 100.0 * done / p.planned : 0.0);
  o << buf;
  if (p.remaining_s) {
    o << (*p.remaining_s > 0.0 ? "; ~" + format_duration(*p.remaining_s) + " left" : "; complete");
    if (*p.remaining_s > 0.0 && p.runs_at_once > 1)
      o << " at " << p.runs_at_once << " runs at a time";
  } else {
    o << "; time left: more than ~" << format_duration(p.remaining_measured_s)
      << " (environments without an estimate not counted)";
  }
  o << "\n";
  return o.str();
}

}  // namespace tarsus::run
