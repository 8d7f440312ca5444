// The MPI evaluator under a real mpirun (3 ranks, oversubscribed: rank 0 runs the GA, two
// workers evaluate; evolve also on 2 ranks): `tarsus evolve --mpi` and `tarsus experiment
// --mpi` store exactly what the threaded runs store, each record reaches the run as it
// arrives, and a SIGKILLed mpirun job resumed with --resume ends with the results of an
// uninterrupted run. Skipped without MPI.
#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

#include "process_util.hpp"
#include "store_dump.hpp"

namespace tarsus::run {
namespace {

namespace fs = std::filesystem;

#if TARSUS_HAVE_MPI && defined(TARSUS_MPIEXEC)
constexpr bool kHaveMpi = true;
const char* const kMpiexec = TARSUS_MPIEXEC;
const char* const kProbe = TARSUS_MPI_PROBE;
#else
constexpr bool kHaveMpi = false;
const char* const kMpiexec = "";
const char* const kProbe = "";
#endif

// argv[0] is the program; stdout and stderr go to `log`.
pid_t spawn(const std::vector<std::string>& args, const fs::path& log) {
  return tarsus::test::spawn(args, log.string());
}
using tarsus::test::wait_exit;

std::string read_file(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> tarsus(std::vector<std::string> args) {
  args.insert(args.begin(), TARSUS_BINARY);
  return args;
}

// `program args` under mpirun on `ranks` ranks, on however few cores there are.
std::vector<std::string> under_mpirun(const std::string& program, const std::vector<std::string>& args, int ranks) {
  std::vector<std::string> cmd = {kMpiexec, "--allow-run-as-root", "--oversubscribe", "-np",
                                  std::to_string(ranks), program};
  cmd.insert(cmd.end(), args.begin(), args.end());
  return cmd;
}

// The job as a cluster runs it: tarsus under mpirun, 3 ranks.
std::vector<std::string> mpirun(std::vector<std::string> args, int ranks = 3) {
  std::vector<std::string> cmd = under_mpirun(TARSUS_BINARY, args, ranks);
  cmd.push_back("--mpi");
  return cmd;
}

int run_logged(const std::vector<std::string>& cmd, const fs::path& log) {
  return wait_exit(spawn(cmd, log));
}

std::string dump(const fs::path& run_dir) {
  ExperimentStore s((run_dir / "experiment.sqlite").string(), false);
  return testing::dump_results(s);
}

fs::path fresh_dir(const std::string& name) {
  const fs::path base = fs::temp_directory_path() / ("tarsus_mpi_test_" + name);
  fs::remove_all(base);
  fs::create_directories(base);
  return base;
}

// Every process below `root` (mpirun's ranks and daemons), from /proc.
std::vector<pid_t> descendants(pid_t root) {
  std::multimap<pid_t, pid_t> children;
  if (DIR* d = ::opendir("/proc")) {
    while (const dirent* e = ::readdir(d)) {
      const pid_t pid = static_cast<pid_t>(std::atoi(e->d_name));
      if (pid <= 0) continue;
      const std::string stat = read_file(fs::path("/proc") / e->d_name / "stat");
      const auto close = stat.rfind(')');
      if (close == std::string::npos) continue;
      std::istringstream rest(stat.substr(close + 2));
      char state = 0;
      pid_t ppid = 0;
      rest >> state >> ppid;
      children.emplace(ppid, pid);
    }
    ::closedir(d);
  }
  std::vector<pid_t> out, todo = {root};
  while (!todo.empty()) {
    const pid_t p = todo.back();
    todo.pop_back();
    for (auto [it, end] = children.equal_range(p); it != end; ++it) {
      out.push_back(it->second);
      todo.push_back(it->second);
    }
  }
  return out;
}

bool alive(pid_t pid) {
  const std::string stat = read_file(fs::path("/proc") / std::to_string(pid) / "stat");
  const auto close = stat.rfind(')');
  return close != std::string::npos && stat.size() > close + 2 && stat[close + 2] != 'Z';
}

int stored_generations(const fs::path& db, const RunKey& key) {
  if (!fs::exists(db)) return -1;
  try {
    ExperimentStore s(db.string(), false);
    return s.last_generation(key).value_or(-1);
  } catch (const std::exception&) {
    return -1;  // not created yet
  }
}

class Mpi : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!kHaveMpi) GTEST_SKIP() << "built without MPI (TARSUS_WITH_MPI=OFF)";
  }
};

TEST_F(Mpi, EvolveOnTwoAndThreeRanksEqualsThreaded) {
  const fs::path base = fresh_dir("evolve");
  const std::vector<std::string> common = {"evolve", "--env", "shape-target", "--generations", "6",
                                           "--population", "10", "--seed", "31"};
  auto args = [&](const char* out, const char* threads) {
    std::vector<std::string> a = common;
    a.insert(a.end(), {"--threads", threads, "--out", (base / out).string()});
    return a;
  };
  ASSERT_EQ(run_logged(tarsus(args("threaded", "2")), base / "threaded.log"), 0)
      << read_file(base / "threaded.log");
  const std::string a = dump(base / "threaded");
  EXPECT_GT(a.size(), 10000u);
  for (const int ranks : {2, 3}) {
    const std::string name = "mpi" + std::to_string(ranks);
    ASSERT_EQ(run_logged(mpirun(args(name.c_str(), "1"), ranks), base / (name + ".log")), 0)
        << read_file(base / (name + ".log"));
    EXPECT_EQ(dump(base / name), a) << ranks << " ranks";
  }
}

TEST_F(Mpi, ExperimentOnThreeRanksEqualsThreaded) {
  const fs::path base = fresh_dir("experiment");
  std::ofstream(base / "exp.toml") << "[run]\nseed = 8\n"
                                      "[ga]\npopulation = 8\nchildren = 8\ngenerations = 4\n"
                                      "[output]\nlegs = \"none\"\n"
                                      "[experiment]\nrepeats = 3\nenvironments = [\"shape-target\"]\n";
  const std::string cfg = (base / "exp.toml").string();
  ASSERT_EQ(run_logged(tarsus({"experiment", cfg, "--threads", "2", "--out", (base / "threaded").string()}),
                       base / "threaded.log"),
            0)
      << read_file(base / "threaded.log");
  ASSERT_EQ(run_logged(mpirun({"experiment", cfg, "--threads", "2", "--out", (base / "mpi").string()}),
                       base / "mpi.log"),
            0)
      << read_file(base / "mpi.log");
  const std::string a = dump(base / "threaded"), b = dump(base / "mpi");
  EXPECT_NE(a.find("shape-target|2|"), std::string::npos);  // all three repeats stored
  EXPECT_EQ(a, b);
}

// Rank 0 hands each record to the run as it arrives, not when the whole batch is back, so
// the runner stores it at once and a killed job loses only the evaluations in flight.
// The probe's second evaluation waits for the first one's report (mpi_report_probe.cpp).
TEST_F(Mpi, EachRecordIsReportedAsItArrives) {
  const fs::path base = fresh_dir("report");
  const int code = run_logged(under_mpirun(kProbe, {(base / "flag").string()}, 2), base / "probe.log");
  EXPECT_EQ(code, 0) << read_file(base / "probe.log");
  EXPECT_NE(read_file(base / "probe.log").find("reported: 0 1"), std::string::npos) << read_file(base / "probe.log");
}

TEST_F(Mpi, KilledJobResumesToTheUninterruptedResult) {
  const fs::path base = fresh_dir("kill");
  auto args = [&](const fs::path& out) {
    return std::vector<std::string>{"evolve", "--env", "shape-target", "--generations", "30", "--seed",
                                    "77", "--threads", "1", "--out", out.string()};
  };
  ASSERT_EQ(run_logged(tarsus(args(base / "full")), base / "full.log"), 0) << read_file(base / "full.log");

  // SIGKILL the whole job (mpirun and every rank, as a scheduler does) mid-run.
  const fs::path killed = base / "killed";
  const fs::path db = killed / "experiment.sqlite";
  const pid_t job = spawn(mpirun(args(killed)), base / "killed.log");
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  int seen = -1;
  while ((seen = stored_generations(db, {"shape-target", 0})) < 5 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  const std::vector<pid_t> ranks = descendants(job);
  ::kill(job, SIGKILL);
  for (const pid_t p : ranks) ::kill(p, SIGKILL);
  const int code = wait_exit(job);
  for (const pid_t p : ranks)
    for (int i = 0; i < 500 && alive(p); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ASSERT_EQ(code, -SIGKILL) << "the job finished before it could be killed (seen " << seen << ")\n"
                            << read_file(base / "killed.log");
  EXPECT_FALSE(ranks.empty());
  const int at_kill = stored_generations(db, {"shape-target", 0});
  EXPECT_GE(at_kill, 5);
  EXPECT_LT(at_kill, 30);

  ASSERT_EQ(run_logged(mpirun({"evolve", "--resume", "--threads", "1", "--out", killed.string()}),
                       base / "resume.log"),
            0)
      << read_file(base / "resume.log");
  const std::string a = dump(base / "full"), b = dump(killed);
  EXPECT_GT(a.size(), 50000u);
  EXPECT_EQ(a, b);
}

}  // namespace
}  // namespace tarsus::run
