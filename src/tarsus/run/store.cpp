#include "tarsus/run/store.hpp"

#include <limits>
#include <nlohmann/json.hpp>

#include "tarsus/genome/genome_json.hpp"
#include "tarsus/run/record_json.hpp"
#include "tarsus/run/run_config.hpp"

namespace tarsus::run {

namespace {
const char* kSchema = R"sql(
CREATE TABLE IF NOT EXISTS meta(key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS runs(
  env TEXT NOT NULL, repeat INTEGER NOT NULL, seed INTEGER NOT NULL,
  generations_target INTEGER NOT NULL, status TEXT NOT NULL,
  PRIMARY KEY(env, repeat));
CREATE TABLE IF NOT EXISTS individuals(
  env TEXT NOT NULL, repeat INTEGER NOT NULL, birth INTEGER NOT NULL,
  generation INTEGER NOT NULL, idx INTEGER NOT NULL,
  parent_a INTEGER, parent_b INTEGER, operators TEXT NOT NULL, genome TEXT NOT NULL,
  status TEXT NOT NULL, reject_kind TEXT NOT NULL, reject_reason TEXT NOT NULL,
  fitness REAL, torque_mean_nm REAL, env_torque_mean_nm REAL, occupancy_percent REAL,
  voxel_count INTEGER NOT NULL, record TEXT NOT NULL, from_cache INTEGER NOT NULL,
  time_shape_s REAL, time_fea_s REAL, time_sim_s REAL, time_cpu_s REAL,
  PRIMARY KEY(env, repeat, birth));
CREATE TABLE IF NOT EXISTS population(
  env TEXT NOT NULL, repeat INTEGER NOT NULL, generation INTEGER NOT NULL,
  rank INTEGER NOT NULL, birth INTEGER NOT NULL,
  PRIMARY KEY(env, repeat, generation, rank));
CREATE TABLE IF NOT EXISTS generations(
  env TEXT NOT NULL, repeat INTEGER NOT NULL, generation INTEGER NOT NULL,
  n_valid INTEGER NOT NULL, n_rejected INTEGER NOT NULL,
  best REAL, mean REAL, worst REAL, stddev REAL, best_birth INTEGER,
  best_voxels INTEGER, mean_voxels REAL, evaluations INTEGER NOT NULL, cache_hits INTEGER NOT NULL,
  wall_s REAL,
  PRIMARY KEY(env, repeat, generation));
CREATE TABLE IF NOT EXISTS pending(
  env TEXT NOT NULL, repeat INTEGER NOT NULL, generation INTEGER NOT NULL,
  genome TEXT NOT NULL, record TEXT NOT NULL,
  time_shape_s REAL, time_fea_s REAL, time_sim_s REAL, time_cpu_s REAL,
  PRIMARY KEY(env, repeat, generation, genome));
)sql";

// Columns added after stores were first written, for opening an older store read-write:
// table, column, type.
struct AddedColumn {
  const char *table, *column, *type;
};
constexpr AddedColumn kAddedColumns[] = {
    {"pending", "time_shape_s", "REAL"}, {"pending", "time_fea_s", "REAL"}, {"pending", "time_sim_s", "REAL"},
    {"individuals", "time_cpu_s", "REAL"}, {"pending", "time_cpu_s", "REAL"}};

const char* kIndividualColumns =
    "birth, generation, idx, parent_a, parent_b, operators, genome, fitness, record, from_cache, "
    "time_shape_s, time_fea_s, time_sim_s, ";

// time_cpu_s, or NULL where a store written by an older build is read without upgrading it
// (opened read-only).
std::string cpu_column(Database& db, const std::string& table, const std::string& prefix) {
  return db.has_column(table, "time_cpu_s") ? prefix + "time_cpu_s" : "NULL";
}

StoredIndividual read_individual(const Statement& s) {
  StoredIndividual out;
  evo::Individual& ind = out.individual;
  ind.birth = s.column_int(0);
  ind.generation = static_cast<int>(s.column_int(1));
  ind.index = static_cast<int>(s.column_int(2));
  ind.parent_a = s.column_is_null(3) ? -1 : s.column_int(3);
  ind.parent_b = s.column_is_null(4) ? -1 : s.column_int(4);
  ind.operators = nlohmann::json::parse(s.column_text(5)).get<std::vector<std::string>>();
  out.genome_json = s.column_text(6);
  ind.genome = genome_from_json(out.genome_json, "experiment store");
  ind.record = record_from_json(s.column_text(8));
  // The column holds the exact double; the JSON copy too, but prefer the column.
  ind.record.fitness = s.column_optional_double(7).value_or(std::numeric_limits<double>::infinity());
  out.from_cache = s.column_int(9) != 0;
  ind.record.time_shape_s = s.column_double(10);
  ind.record.time_fea_s = s.column_double(11);
  ind.record.time_sim_s = s.column_double(12);
  ind.record.time_cpu_s = s.column_optional_double(13).value_or(0.0);  // NULL: older builds
  return out;
}
}  // namespace

ExperimentStore::ExperimentStore(const std::string& path, bool create) : db_(path, create) {
  db_.exec("PRAGMA journal_mode=WAL");
  db_.exec("PRAGMA synchronous=NORMAL");
  db_.exec(kSchema);
  // Under the write lock, so that two connections opening an old store at once do not
  // both add a column. A store file this process may not write keeps its old table:
  // only a run writes pending rows, and a run must be able to write.
  bool missing = false;
  for (const auto& c : kAddedColumns) missing = missing || !db_.has_column(c.table, c.column);
  if (missing && !db_.read_only()) {
    Transaction tx(db_);
    for (const auto& c : kAddedColumns)
      if (!db_.has_column(c.table, c.column))
        db_.exec(std::string("ALTER TABLE ") + c.table + " ADD COLUMN " + c.column + " " + c.type);
    tx.commit();
  }
  if (!meta("store_schema")) set_meta("store_schema", std::to_string(kStoreSchemaVersion));
}

ExperimentStore::ExperimentStore(const std::string& path, Database::ReadOnly ro) : db_(path, ro) {}

void ExperimentStore::set_meta(const std::string& key, const std::string& value) {
  db_.prepare("INSERT INTO meta(key, value) VALUES(?, ?) ON CONFLICT(key) DO UPDATE SET value = excluded.value")
      .bind(1, key)
      .bind(2, value)
      .run();
}

std::optional<std::string> ExperimentStore::meta(const std::string& key) {
  Statement s = db_.prepare("SELECT value FROM meta WHERE key = ?");
  s.bind(1, key);
  if (!s.step()) return std::nullopt;
  return s.column_text(0);
}

void ExperimentStore::begin_run(const RunKey& run, std::uint64_t seed, int generations_target) {
  db_.prepare(
         "INSERT INTO runs(env, repeat, seed, generations_target, status) VALUES(?, ?, ?, ?, 'running') "
         "ON CONFLICT(env, repeat) DO UPDATE SET generations_target = excluded.generations_target, "
         "status = 'running'")
      .bind(1, run.env)
      .bind(2, run.repeat)
      .bind(3, static_cast<std::int64_t>(seed))
      .bind(4, generations_target)
      .run();
}

void ExperimentStore::finish_run(const RunKey& run) {
  db_.prepare("UPDATE runs SET status = 'done' WHERE env = ? AND repeat = ?")
      .bind(1, run.env)
      .bind(2, run.repeat)
      .run();
}

std::vector<RunKey> ExperimentStore::runs() {
  std::vector<RunKey> out;
  Statement s = db_.prepare("SELECT env, repeat FROM runs ORDER BY env, repeat");
  while (s.step()) out.push_back({s.column_text(0), static_cast<int>(s.column_int(1))});
  return out;
}

std::optional<std::string> ExperimentStore::run_status(const RunKey& run) {
  Statement s = db_.prepare("SELECT status FROM runs WHERE env = ? AND repeat = ?");
  s.bind(1, run.env).bind(2, run.repeat);
  if (!s.step()) return std::nullopt;
  return s.column_text(0);
}

void ExperimentStore::write_generation(const RunKey& run, int generation,
                                       const std::vector<evo::Individual>& evaluated,
                                       const std::vector<bool>& from_cache,
                                       const std::vector<evo::Individual>& survivors,
                                       const evo::GenerationStats& st, double wall_s) {
  Transaction tx(db_);
  Statement ins = db_.prepare(
      "INSERT INTO individuals(env, repeat, birth, generation, idx, parent_a, parent_b, operators, "
      "genome, status, reject_kind, reject_reason, fitness, torque_mean_nm, env_torque_mean_nm, "
      "occupancy_percent, voxel_count, record, from_cache, time_shape_s, time_fea_s, time_sim_s, "
      "time_cpu_s) VALUES(?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?)");
  int hits = 0;
  for (std::size_t i = 0; i < evaluated.size(); ++i) {
    const evo::Individual& ind = evaluated[i];
    const EvaluationRecord& r = ind.record;
    const bool cached = i < from_cache.size() && from_cache[i];
    hits += cached;
    ins.bind(1, run.env).bind(2, run.repeat).bind(3, ind.birth).bind(4, ind.generation).bind(5, ind.index);
    if (ind.parent_a >= 0) ins.bind(6, ind.parent_a); else ins.bind_null(6);
    if (ind.parent_b >= 0) ins.bind(7, ind.parent_b); else ins.bind_null(7);
    ins.bind(8, nlohmann::json(ind.operators).dump())
        .bind(9, genome_to_json(ind.genome, -1))
        .bind(10, status_name(r.status))
        .bind(11, r.reject_kind)
        .bind(12, r.reject_reason)
        .bind(13, r.ok() ? r.fitness : std::numeric_limits<double>::quiet_NaN())
        .bind(14, r.torque_mean_nm)
        .bind(15, r.env_torque_mean_nm)
        .bind(16, r.occupancy_percent)
        .bind(17, r.voxel_count)
        .bind(18, record_to_json(r))
        .bind(19, cached ? 1 : 0)
        .bind(20, r.time_shape_s)
        .bind(21, r.time_fea_s)
        .bind(22, r.time_sim_s)
        .bind(23, r.time_cpu_s);
    ins.run();
  }
  Statement pop = db_.prepare(
      "INSERT INTO population(env, repeat, generation, rank, birth) VALUES(?,?,?,?,?)");
  for (std::size_t k = 0; k < survivors.size(); ++k)
    pop.bind(1, run.env).bind(2, run.repeat).bind(3, generation).bind(4, static_cast<int>(k))
        .bind(5, survivors[k].birth).run();
  Statement gen = db_.prepare(
      "INSERT INTO generations(env, repeat, generation, n_valid, n_rejected, best, mean, worst, "
      "stddev, best_birth, best_voxels, mean_voxels, evaluations, cache_hits, wall_s) "
      "VALUES(?,?,?,?,?,?,?,?,?,?,?,?,?,?,?)");
  gen.bind(1, run.env).bind(2, run.repeat).bind(3, generation).bind(4, st.n_valid)
      .bind(5, st.n_rejected).bind(6, st.best).bind(7, st.mean).bind(8, st.worst).bind(9, st.stddev);
  if (st.best_birth >= 0) gen.bind(10, st.best_birth); else gen.bind_null(10);
  gen.bind(11, st.best_voxels).bind(12, st.mean_voxels)
      .bind(13, static_cast<int>(evaluated.size()) - hits).bind(14, hits).bind(15, wall_s);
  gen.run();
  Statement done = db_.prepare("DELETE FROM pending WHERE env = ? AND repeat = ? AND generation <= ?");
  done.bind(1, run.env).bind(2, run.repeat).bind(3, generation).run();
  tx.commit();
}

void ExperimentStore::write_pending(const RunKey& run, int generation, const std::string& genome_json,
                                    const EvaluationRecord& record) {
  Statement s = db_.prepare(
      "INSERT OR REPLACE INTO pending(env, repeat, generation, genome, record, time_shape_s, "
      "time_fea_s, time_sim_s, time_cpu_s) VALUES(?,?,?,?,?,?,?,?,?)");
  s.bind(1, run.env).bind(2, run.repeat).bind(3, generation).bind(4, genome_json)
      .bind(5, record_to_json(record)).bind(6, record.time_shape_s).bind(7, record.time_fea_s)
      .bind(8, record.time_sim_s).bind(9, record.time_cpu_s).run();
}

std::vector<std::pair<std::string, EvaluationRecord>> ExperimentStore::load_pending(const RunKey& run,
                                                                                    int generation) {
  Statement s = db_.prepare(
      "SELECT genome, record, time_shape_s, time_fea_s, time_sim_s, " + cpu_column(db_, "pending", "") +
      " FROM pending "
      "WHERE env = ? AND repeat = ? AND generation = ? ORDER BY genome");
  s.bind(1, run.env).bind(2, run.repeat).bind(3, generation);
  std::vector<std::pair<std::string, EvaluationRecord>> out;
  while (s.step()) {
    EvaluationRecord r = record_from_json(s.column_text(1));
    // NULL in stores written before the columns existed: the time is then unknown (0).
    r.time_shape_s = s.column_optional_double(2).value_or(0.0);
    r.time_fea_s = s.column_optional_double(3).value_or(0.0);
    r.time_sim_s = s.column_optional_double(4).value_or(0.0);
    r.time_cpu_s = s.column_optional_double(5).value_or(0.0);
    out.emplace_back(s.column_text(0), std::move(r));
  }
  return out;
}

std::optional<int> ExperimentStore::last_generation(const RunKey& run) {
  Statement s = db_.prepare("SELECT MAX(generation) FROM generations WHERE env = ? AND repeat = ?");
  s.bind(1, run.env).bind(2, run.repeat);
  if (!s.step() || s.column_is_null(0)) return std::nullopt;
  return static_cast<int>(s.column_int(0));
}

std::vector<evo::Individual> ExperimentStore::load_population(const RunKey& run, int generation) {
  Statement s = db_.prepare(
      "SELECT i.birth, i.generation, i.idx, i.parent_a, i.parent_b, i.operators, i.genome, "
      "i.fitness, i.record, i.from_cache, i.time_shape_s, i.time_fea_s, i.time_sim_s, " +
      cpu_column(db_, "individuals", "i.") +
      " FROM population p JOIN individuals i ON i.env = p.env AND i.repeat = p.repeat AND "
      "i.birth = p.birth WHERE p.env = ? AND p.repeat = ? AND p.generation = ? ORDER BY p.rank");
  s.bind(1, run.env).bind(2, run.repeat).bind(3, generation);
  std::vector<evo::Individual> out;
  while (s.step()) out.push_back(read_individual(s).individual);
  return out;
}

std::vector<StoredIndividual> ExperimentStore::load_individuals(const RunKey& run) {
  Statement s = db_.prepare(std::string("SELECT ") + kIndividualColumns + cpu_column(db_, "individuals", "") +
                            " FROM individuals WHERE env = ? AND repeat = ? ORDER BY birth");
  s.bind(1, run.env).bind(2, run.repeat);
  std::vector<StoredIndividual> out;
  while (s.step()) out.push_back(read_individual(s));
  return out;
}

std::vector<evo::GenerationStats> ExperimentStore::load_stats(const RunKey& run) {
  Statement s = db_.prepare(
      "SELECT generation, n_valid, n_rejected, best, mean, worst, stddev, best_birth, best_voxels, "
      "mean_voxels FROM generations WHERE env = ? AND repeat = ? ORDER BY generation");
  s.bind(1, run.env).bind(2, run.repeat);
  std::vector<evo::GenerationStats> out;
  while (s.step()) {
    evo::GenerationStats g;
    g.generation = static_cast<int>(s.column_int(0));
    g.n_valid = static_cast<int>(s.column_int(1));
    g.n_rejected = static_cast<int>(s.column_int(2));
    g.best = s.column_double(3);
    g.mean = s.column_double(4);
    g.worst = s.column_double(5);
    g.stddev = s.column_double(6);
    g.best_birth = s.column_is_null(7) ? -1 : s.column_int(7);
    g.best_voxels = static_cast<int>(s.column_int(8));
    g.mean_voxels = s.column_double(9);
    out.push_back(g);
  }
  return out;
}

}  // namespace tarsus::run
