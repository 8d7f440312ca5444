#include "tarsus/fea/calculix.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "tarsus/fea/screen.hpp"
#include "tarsus/fea/validation.hpp"

namespace tarsus::fea {
namespace {

TEST(Calculix, DeckHasEveryCard) {
  LoadCase lc;
  lc.bottom_force_n = Vec3(4, 0, 0);
  const StaticResult r = solve_grid(cantilever_grid(1, 2, 0.005), pla(), lc);
  const std::string deck = calculix_deck(r.mesh, r.force_n, pla(), "t");
  for (const char* card : {"*NODE, NSET=NALL", "*ELEMENT, TYPE=C3D8", "*BOUNDARY", "*CLOAD",
                           "*MATERIAL, NAME=PLA", "*ELASTIC", "*DENSITY", "*STATIC",
                           "*NODE FILE", "*NODE PRINT", "*END STEP"})
    EXPECT_NE(deck.find(card), std::string::npos) << card;
  EXPECT_NE(deck.find("\n1, 1, 2, 6, 5, 3, 4, 8, 7\n"), std::string::npos) << deck;  // C3D8 order
  EXPECT_NE(deck.find("9, 1, 1\n"), std::string::npos);  // 4 N over 4 tip nodes (ids 9..12)
}

TEST(Calculix, ParsesDatDisplacements) {
  const std::string dat =
      "\n                        S T E P       1\n\n"
      " displacements (vx,vy,vz) for set NALL and time  0.1000000E+01\n\n"
      "         1  0.000000E+00  0.000000E+00  0.000000E+00\n"
      "         2  1.500000E-05 -2.000000E-07  3.100000E-09\n";
  const auto u = parse_ccx_displacements(dat);
  ASSERT_EQ(u.size(), 2u);
  EXPECT_DOUBLE_EQ(u.at(2).x(), 1.5e-5);
  EXPECT_DOUBLE_EQ(u.at(2).y(), -2e-7);
  EXPECT_ANY_THROW(parse_ccx_displacements("nothing here"));
}

// The independent check: ccx on the identical mesh and nodal loads. Needs Debian's
// calculix-ccx (scripts/install-deps.sh --test installs it).
TEST(Calculix, CantileverMatchesCcxWithinOnePercent) {
  ASSERT_TRUE(calculix_available()) << "ccx not on PATH: run scripts/install-deps.sh --test";
  LoadCase lc;
  lc.bottom_force_n = Vec3(10.0, -3.0, 2.0);
  lc.pressures.push_back(FacePressure{5e4, Vec3(0, 0, 1), 0.03});
  SolverOptions so;
  so.relative_tolerance = 1e-10;
  const StaticResult r = solve_grid(cantilever_grid(3, 12, 0.005), pla(), lc, so);
  const std::string dir = (std::filesystem::temp_directory_path() /
                           ("tarsus-fea-test-" + std::to_string(::getpid())))
                              .string();
  const auto u = run_calculix(calculix_deck(r.mesh, r.force_n, pla(), "test"), dir);
  std::filesystem::remove_all(dir);
  ASSERT_EQ(static_cast<int>(u.size()), r.mesh.node_count());
  double ccx_max = 0.0, worst_node_diff = 0.0;
  for (const auto& [id, d] : u) {
    ccx_max = std::max(ccx_max, d.norm());
    worst_node_diff = std::max(worst_node_diff, (d - Vec3(r.displacement_m.segment<3>(3 * (id - 1)))).norm());
  }
  EXPECT_NEAR(r.max_displacement_m, ccx_max, 0.01 * ccx_max);
  EXPECT_LT(worst_node_diff, 0.01 * ccx_max);
  RecordProperty("ccx_max_displacement_m", std::to_string(ccx_max));
  RecordProperty("tarsus_max_displacement_m", std::to_string(r.max_displacement_m));
  std::printf("ccx max |u| %.9e m, tarsus %.9e m, rel diff %.2e, worst node %.2e\n", ccx_max,
              r.max_displacement_m, std::abs(r.max_displacement_m / ccx_max - 1), worst_node_diff / ccx_max);
}

}  // namespace
}  // namespace tarsus::fea
