// Kill test: a `tarsus evolve` process is SIGKILLed mid-run, `--resume` continues it, and
// the stored results equal those of an uninterrupted run with the same seed.
#include <signal.h>
#include <sys/wait.h>
#include <fcntl.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "process_util.hpp"
#include "store_dump.hpp"

namespace tarsus::run {
namespace {

namespace fs = std::filesystem;

// `tarsus ARGS`, its output discarded.
pid_t spawn(const std::vector<std::string>& args) {
  std::vector<std::string> argv{TARSUS_BINARY};
  argv.insert(argv.end(), args.begin(), args.end());
  return tarsus::test::spawn(argv);
}
using tarsus::test::wait_exit;

std::vector<std::string> evolve_args(const fs::path& out, const char* threads) {
  return {"evolve", "--env", "shape-target", "--generations", "30", "--seed", "77",
          "--threads", threads, "--out", out.string()};
}

int stored_generations(const fs::path& db) {
  if (!fs::exists(db)) return -1;
  try {
    ExperimentStore s(db.string(), false);
    return s.last_generation({"shape-target", 0}).value_or(-1);
  } catch (const std::exception&) {
    return -1;  // not created yet
  }
}

TEST(ResumeKill, SigkillThenResumeEqualsUninterrupted) {
  const fs::path base = fs::temp_directory_path() / "tarsus_resume_kill_test";
  fs::remove_all(base);
  fs::create_directories(base);
  ASSERT_EQ(wait_exit(spawn(evolve_args(base / "full", "2"))), 0);

  const fs::path killed = base / "killed";
  const pid_t pid = spawn(evolve_args(killed, "2"));
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  int seen = -1;
  while ((seen = stored_generations(killed / "experiment.sqlite")) < 8 &&
         std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  ::kill(pid, SIGKILL);
  const int code = wait_exit(pid);
  ASSERT_EQ(code, -SIGKILL) << "the run finished before it could be killed (seen " << seen << ")";
  const int at_kill = stored_generations(killed / "experiment.sqlite");
  EXPECT_GE(at_kill, 8);
  EXPECT_LT(at_kill, 30);

  std::vector<std::string> resume = {"evolve", "--resume", "--threads", "1", "--out", killed.string()};
  ASSERT_EQ(wait_exit(spawn(resume)), 0);

  ExperimentStore a((base / "full" / "experiment.sqlite").string(), false);
  ExperimentStore b((killed / "experiment.sqlite").string(), false);
  const std::string da = testing::dump_results(a), db = testing::dump_results(b);
  EXPECT_GT(da.size(), 50000u);
  EXPECT_EQ(da, db);
}

}  // namespace
}  // namespace tarsus::run
