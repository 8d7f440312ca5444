// The text helpers of the analysis tables.
#include "tarsus/analysis/json_util.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace {

using namespace tarsus::analysis;

// Pads by characters on screen, not bytes: "±" (2 bytes) and "–" (3 bytes) count as one.
TEST(PadRight, CountsCharactersNotBytes) {
  EXPECT_EQ(pad_right("ab", 5), "ab   ");
  EXPECT_EQ(pad_right("1 ± 2", 7), "1 ± 2  ");
  EXPECT_EQ(pad_right("–", 3), "–  ");
  EXPECT_EQ(pad_right("longer", 3), "longer");  // never cut
}

// A column of such cells lines up: every padded cell is the same width on screen.
TEST(PadRight, MixedCellsLineUp) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const std::string& cell : {format_mean_se(0.3251, 0.022), format_mean_se(nan, nan),
                                  format_mean_se(1.203, nan), std::string("plain")}) {
    int shown = 0;
    for (unsigned char c : pad_right(cell, 30)) shown += (c & 0xC0) != 0x80;
    EXPECT_EQ(shown, 30) << cell;
  }
}

}  // namespace
