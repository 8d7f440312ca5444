#pragma once
// The print-only mounting bracket (DESIGN §2): a rectangular plate above the leg's top
// face (y < 0 in the grid frame) with four round through-holes for M3 inserts or bolts.
// Parameters in configs/bracket.toml.
//
// The plate is its own closed, oriented 2-manifold (genus 4). It overlaps the leg by
// overlap_mm, and the leg plus bracket are written as two shells in one file: slicers
// print the union of overlapping shells; no boolean union is computed here.
#include <string>

#include "tarsus/shape/mesh.hpp"
#include "tarsus/shape/voxel_grid.hpp"

namespace tarsus {

struct BracketParams {
  double width_x_m = 0.080;
  double depth_z_m = 0.080;
  double thickness_m = 0.005;
  double overlap_m = 0.0005;
  double hole_diameter_m = 0.004;
  double hole_spacing_x_m = 0.064;
  double hole_spacing_z_m = 0.064;
  int segments_per_side = 6;
};

// Parses the [bracket] table of a TOML text (millimetres in the file) and checks it
// (positive sizes, holes inside the plate with a wall between them and the edges).
// Throws InputError naming `source` and the key. Missing keys keep their defaults;
// unknown keys are refused.
BracketParams bracket_params_from_toml(const std::string& text, const std::string& source);

// Checks the parameters; throws InputError(source, key, problem).
void validate(const BracketParams& p, const std::string& source);

// The plate, centred at (centre_x_m, ·, centre_z_m), spanning y ∈ [−thickness, overlap].
TriangleMesh make_bracket(const BracketParams& p, double centre_x_m, double centre_z_m);

// Concatenates two meshes (separate shells in one mesh).
TriangleMesh merge_meshes(const TriangleMesh& a, const TriangleMesh& b);

// The print file's mesh: the leg plus the plate centred on its grid's top face (the x and
// z centre of the grid), as `tarsus shape --bracket` and `tarsus export --bracket` write it.
TriangleMesh with_bracket(const TriangleMesh& leg, const BracketParams& p, const VoxelGrid& grid);

}  // namespace tarsus
