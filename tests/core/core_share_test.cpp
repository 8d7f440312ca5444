#include "tarsus/core/core_share.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <optional>
#include <string>
#include <thread>

namespace tarsus::core {
namespace {

// Each running evaluation's team is the cores divided among those running now, never 0.
TEST(CoreShare, TheCoresAreDividedAmongTheEvaluationsRunningNow) {
  CoreShare share(4);
  EXPECT_EQ(share.cores(), 4);
  EXPECT_EQ(share.team(), 4);  // none running: the next one gets them all
  share.enter();
  EXPECT_EQ(share.team(), 4);
  share.enter();
  EXPECT_EQ(share.team(), 2);
  share.enter();
  EXPECT_EQ(share.team(), 1);  // 4 / 3, rounded down: never more threads than cores
  for (int i = 0; i < 3; ++i) share.enter();
  EXPECT_EQ(share.team(), 1);  // more evaluations than cores: one each
  for (int i = 0; i < 5; ++i) share.leave();
  EXPECT_EQ(share.running(), 1);
  EXPECT_EQ(share.team(), 4);
  EXPECT_GE(CoreShare(0).cores(), 1);  // the machine's
}

// omp_team_size() answers from the share the calling thread is in, and only there.
TEST(CoreShare, ATeamIsAskedOfTheShareTheThreadIsIn) {
  const int outside = omp_team_size();
  EXPECT_GE(outside, 1);
  CoreShare share(6);
  {
    const ScopedCoreShare a(&share);
    EXPECT_EQ(share.running(), 1);
    EXPECT_EQ(omp_team_size(), 6);
    int other_thread = 0;
    std::thread t([&] { other_thread = omp_team_size(); });  // not in the share
    t.join();
    EXPECT_EQ(other_thread, outside);
    std::thread u([&] {
      const ScopedCoreShare b(&share);
      other_thread = omp_team_size();
    });
    u.join();
    EXPECT_EQ(other_thread, 3);  // two were running
    EXPECT_EQ(omp_team_size(), 6);  // the other one has left
  }
  EXPECT_EQ(share.running(), 0);
  EXPECT_EQ(omp_team_size(), outside);
  const ScopedCoreShare none(nullptr);
  EXPECT_EQ(omp_team_size(), outside);
}

// With OMP_NUM_THREADS set there is no share: the user's setting decides every team.
TEST(CoreShare, OmpNumThreadsMeansNoShare) {
  std::optional<std::string> saved;
  if (const char* v = std::getenv("OMP_NUM_THREADS")) saved = v;
  ::setenv("OMP_NUM_THREADS", "3", 1);
  EXPECT_EQ(make_core_share(2), nullptr);
  ::unsetenv("OMP_NUM_THREADS");
  const auto share = make_core_share(2);
  ASSERT_NE(share, nullptr);
  EXPECT_EQ(share->cores(), 2);
  if (saved) ::setenv("OMP_NUM_THREADS", saved->c_str(), 1);
}

}  // namespace
}  // namespace tarsus::core
