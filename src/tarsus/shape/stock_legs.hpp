#pragma once
// Stock tibiae: hand-designed reference legs built from analytic shapes, to measure evolved
// legs against (baselines/ in the repository holds them as STL; `tarsus baseline
// --write-stl DIR` regenerates those files from this code, byte for byte).
//
// All are closed oriented 2-manifolds in the grid frame (voxel_grid.hpp), millimetre
// sizes below, mounting face on y = 0, 160 mm long, centred on the joint axis x = z = 40:
//   cylinder_round_foot  Ø20 mm round tube, y 0–140, ending in a Ø25 mm ball (bottom at
//                        y = 160): the usual hexapod tibia (a tube with a rubber-ball foot)
//   square_rod           20 × 20 mm square bar, y 0–160
//   paddle_foot          10 mm thick plate (x 35–45): a 20 mm wide stem (z 30–50) to
//                        y = 110 flaring by y = 125 into a 60 mm wide blade (z 10–70) that
//                        faces the sweep direction (+x)
//   forked_foot          10 mm thick plate (x 35–45): a 20 mm wide stem to y = 100 that
//                        splits at y = 120 into two 10 mm prongs whose tips are 50 mm apart
//                        (z 10–20 and 60–70) across the sweep
// Sizes on the 5 mm grid where the shape allows, so the voxel model (δ, FEA) matches the
// solid closely.
#include <string>
#include <vector>

#include "tarsus/shape/mesh.hpp"

namespace tarsus {

struct StockLeg {
  std::string name;         // file stem in baselines/
  std::string description;  // one line
  TriangleMesh mesh;        // metres, grid frame
};

std::vector<StockLeg> stock_legs();

// Building blocks (exposed for tests). Surface of revolution about the y axis through
// (axis_x, axis_z): profile = (radius, y) pairs from the top (y = 0) down; the top is
// closed by a disc, the bottom by a disc or, when the last radius is 0, a pole.
TriangleMesh lathe_mesh(const std::vector<std::pair<double, double>>& profile_ry, double axis_x,
                        double axis_z, int segments);
// A simple polygon given as (z, y) points (either orientation) extruded along x over
// [x0, x1]; caps triangulated by ear clipping.
TriangleMesh extrude_zy_polygon(const std::vector<std::pair<double, double>>& polygon_zy, double x0,
                                double x1);

}  // namespace tarsus
