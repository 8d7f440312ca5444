#include "tarsus/fea/validation.hpp"

#include <gtest/gtest.h>

namespace tarsus::fea {
namespace {

TEST(Validation, EveryCasePasses) {
  const auto cases = fea_validation_cases();
  ASSERT_GE(cases.size(), 2u);
  for (const auto& c : cases) {
    EXPECT_EQ(c.module, "fea");
    for (const ValidationResult& r : c.run()) {
      std::printf("%s: measured %.6e reference %.6e error %.4f tolerance %.4f %s\n", r.name.c_str(),
                  r.measured, r.reference, r.error, r.tolerance, r.note.c_str());
      EXPECT_TRUE(r.pass) << r.name << " error " << r.error;
    }
  }
}

TEST(Validation, CantileverConvergesTowardsBeamTheoryWithRefinement) {
  // Same beam (10 mm square, 100 mm long), 2 and 4 elements through the thickness.
  const CantileverRun coarse = run_cantilever(2, 20, 0.005, 10.0);
  const CantileverRun fine = run_cantilever(4, 40, 0.0025, 10.0);
  const double e_coarse = std::abs(coarse.tip_deflection_m / coarse.euler_bernoulli_m - 1);
  const double e_fine = std::abs(fine.tip_deflection_m / fine.euler_bernoulli_m - 1);
  EXPECT_LT(fine.tip_deflection_m, fine.euler_bernoulli_m);  // locking: stiff
  EXPECT_LT(e_fine, 0.5 * e_coarse);
}

}  // namespace
}  // namespace tarsus::fea
