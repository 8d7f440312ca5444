// Launched by Mpi.EachRecordIsReportedAsItArrives (mpi_evaluator_test.cpp) as
// `mpirun -np 2 tarsus_mpi_report_probe FLAG`. Rank 1 evaluates a batch of two on two
// threads with a "gated" objective: individual 0 returns at once; individual 1 waits
// until the file FLAG exists, which rank 0 creates when it is handed individual 0's
// record. If rank 0 reported the records only once the whole batch was back, individual 1
// would wait out its 20 s and score 2 instead of 1. Exits 0 when the records were
// reported in the order 0, 1 and individual 1 saw the flag; prints what it saw.
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <thread>

#include "tarsus/run/mpi_evaluator.hpp"
#include "tarsus/run/run_config.hpp"

namespace {

using namespace tarsus;
using namespace tarsus::run;
namespace fs = std::filesystem;

class GatedObjective : public Objective {
 public:
  explicit GatedObjective(fs::path flag) : flag_(std::move(flag)) {}
  EvaluationRecord evaluate(const Genome&, const EvalContext& ctx) const override {
    EvaluationRecord r;
    r.fitness = 0.0;
    if (ctx.individual == 0) return r;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (!fs::exists(flag_) && std::chrono::steady_clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    r.fitness = fs::exists(flag_) ? 1.0 : 2.0;
    return r;
  }

 private:
  fs::path flag_;
};

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: tarsus_mpi_report_probe FLAG_FILE\n";
    return 64;
  }
  const fs::path flag = argv[1];
  MpiSession session;
  ObjectiveRegistry objectives;
  objectives.add({"gated", "test objective: individual 1 waits for rank 0's first report", false,
                  [flag](const std::string&, const std::string&) -> ObjectiveFactory {
                    return [flag] { return std::make_unique<GatedObjective>(flag); };
                  }});
  if (!session.is_root()) {
    mpi_worker_main(session, 2, objectives);
    return 0;
  }
  if (session.size() != 2) {
    std::cerr << "run on exactly 2 ranks\n";
    return 64;
  }
  RunConfig config;
  MpiPool pool(session, config_to_toml(config), "probe", {"gated"});
  Rng rng(5);
  const Genome genome = random_genome(rng, config.ga.limits);
  std::vector<std::size_t> order;
  std::vector<EvaluationRecord> out;
  pool.drive([&] {
    const auto evaluator = pool.evaluator(0);
    const std::vector<EvalRequest> batch = {{&genome, {1, 0, 0, 0}}, {&genome, {1, 0, 0, 1}}};
    out = evaluator->evaluate(batch, [&](std::size_t i, const EvaluationRecord&) {
      order.push_back(i);
      if (i == 0) std::ofstream(flag) << "rank 0 has individual 0's record\n";
    });
  });
  std::cout << "reported:";
  for (const std::size_t i : order) std::cout << ' ' << i;
  std::cout << "\nfitness of individual 1: " << out.at(1).fitness << " (1 = saw the flag, 2 = timed out)\n";
  return order == std::vector<std::size_t>{0, 1} && out.at(1).fitness == 1.0 ? 0 : 1;
}
