// The voxel file: round trip and one-line refusals.
#include <gtest/gtest.h>

#include "tarsus/core/error.hpp"
#include "tarsus/shape/voxel_json.hpp"

namespace tarsus {
namespace {

TEST(VoxelJson, RoundTrip) {
  VoxelGrid g;
  g.set(0, 0, 0, true);
  g.set(15, 31, 15, true);
  g.set(3, 7, 9, true);
  EXPECT_EQ(voxel_grid_from_json(voxel_grid_to_json(g), "v.json"), g);
}

TEST(VoxelJson, BadFilesNameTheField) {
  const struct {
    const char* text;
    const char* message;
  } cases[] = {
      {"[]", "must be a JSON object"},
      {R"({"dims":[16,32,16],"voxel_size_m":0.005})", "field 'occupied': missing"},
      {R"({"dims":[16,32],"voxel_size_m":0.005,"occupied":[]})", "field 'dims': must be an array of 3"},
      {R"({"dims":[16,32,16],"voxel_size_m":0.005,"occupied":[[0,32,0]]})", "field 'occupied[0][1]': value 32 outside [0, 31]"},
      {R"({"dims":[16,32,16],"voxel_size_m":0.005,"occupied":[[1,1,1],[1,1,1]]})", "field 'occupied[1]': duplicate voxel"},
  };
  for (const auto& c : cases) {
    try {
      voxel_grid_from_json(c.text, "v.json");
      ADD_FAILURE() << c.text;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace tarsus
