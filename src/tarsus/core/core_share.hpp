#pragma once
// The cores a group of evaluations running side by side share, and the OpenMP team each
// of their parallel loops asks for.
//
// The gravel DEM and the water solver run OpenMP loops inside an evaluation; an
// evaluator runs several evaluations at once on its own threads. A fixed team per
// evaluation (cores ÷ evaluation threads) leaves cores idle whenever fewer evaluations
// are running than there are threads: the last stride of a generation, the last run of an
// experiment. So the team is chosen at every loop: each running evaluation gets
// max(1, cores ÷ evaluations running now), read from the CoreShare its thread has
// joined (ScopedCoreShare). Both solvers give bit-identical results for any team size
// (tests/env/gravel, tests/env/fluid), so this changes how fast, never what.
#include <atomic>
#include <memory>

namespace tarsus::core {

class CoreShare {
 public:
  explicit CoreShare(int cores);  // ≤ 0: the machine's cores
  int cores() const { return cores_; }
  int running() const { return running_.load(std::memory_order_relaxed); }
  // The team of each running evaluation (all the cores while none is running).
  int team() const;
  void enter() { running_.fetch_add(1, std::memory_order_relaxed); }
  void leave() { running_.fetch_sub(1, std::memory_order_relaxed); }

 private:
  int cores_;
  std::atomic<int> running_{0};
};

// A share of `cores` cores, or none (nullptr) when OMP_NUM_THREADS is set: the user's
// choice then decides every team, as OpenMP's own setting.
std::shared_ptr<CoreShare> make_core_share(int cores);

// For the calling thread's lifetime of this object: counts one evaluation running in
// `share` and makes omp_team_size() answer from it; the share it replaces on this thread
// answers again after it. nullptr does nothing.
class ScopedCoreShare {
 public:
  explicit ScopedCoreShare(CoreShare* share);
  ~ScopedCoreShare();
  ScopedCoreShare(const ScopedCoreShare&) = delete;
  ScopedCoreShare& operator=(const ScopedCoreShare&) = delete;

 private:
  CoreShare* share_;
  CoreShare* saved_;
};

// The team a parallel loop on this thread asks for (num_threads clause): the share's
// team() inside a ScopedCoreShare, otherwise OpenMP's own (omp_get_max_threads()); 1
// without OpenMP.
int omp_team_size();

}  // namespace tarsus::core
