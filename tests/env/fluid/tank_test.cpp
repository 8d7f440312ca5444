#include "tarsus/env/fluid/tank.hpp"

#include <gtest/gtest.h>

#include "tarsus/env/fluid/dfsph_solver.hpp"
#include "tarsus/env/fluid/particle_sampling.hpp"

namespace tarsus::fluid {
namespace {

// A settle whose length is not a whole number of steps must not end on a short remainder
// step: its density correction (Δv ∝ 1/Δt) went into the warm start of the next step and
// set the whole tank moving (a 1 µs remainder took a 60 mm cube of water at rest to over
// 10³ m/s within three steps; the 3.33 mm plate-drag tank to 3 m/s).
TEST(Relax, EndsAtRestWhateverItsLength) {
  FluidParams p;
  const double L = 0.06;
  const Vec3 lo(0, 0, 0), hi(L, L, L);
  DfsphSolver s(p, lo, Vec3(L, L, L + 0.05));
  s.set_fluid(fill_block(lo, hi, p.spacing_m));
  s.set_static_boundary(container_walls(p, lo, Vec3(L, L, L + 0.03)));
  relax(s, 0.1 + 1e-6);
  double vmax = 0.0;
  for (int i = 0; i < 5; ++i) {
    s.step(s.even_dt(1e-3, 1e-3));
    vmax = std::max(vmax, s.last_stats().max_speed_mps);
  }
  // The column's own noise after a settle is a few cm/s (0.03–0.04 m/s here).
  EXPECT_LT(vmax, 0.1);
}

}  // namespace
}  // namespace tarsus::fluid
