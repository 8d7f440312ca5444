#include "tarsus/core/core_share.hpp"

#include <algorithm>
#include <cstdlib>
#include <thread>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace tarsus::core {

namespace {
thread_local CoreShare* t_share = nullptr;
}  // namespace

CoreShare::CoreShare(int cores)
    : cores_(cores > 0 ? cores : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()))) {}

int CoreShare::team() const { return std::max(1, cores_ / std::max(1, running())); }

std::shared_ptr<CoreShare> make_core_share(int cores) {
  if (std::getenv("OMP_NUM_THREADS") != nullptr) return nullptr;
  return std::make_shared<CoreShare>(cores);
}

ScopedCoreShare::ScopedCoreShare(CoreShare* share) : share_(share), saved_(t_share) {
  if (share_ == nullptr) return;
  share_->enter();
  t_share = share_;
}

ScopedCoreShare::~ScopedCoreShare() {
  if (share_ == nullptr) return;
  t_share = saved_;
  share_->leave();
}

int omp_team_size() {
  if (t_share != nullptr) return t_share->team();
#ifdef _OPENMP
  return omp_get_max_threads();
#else
  return 1;
#endif
}

}  // namespace tarsus::core
