#pragma once
// Writes printable leg files (legs/ of a run directory, `tarsus export`) with the shape
// module: voxelize → build_surface (smoothed, decimated) → STL or OBJ in millimetres,
// optionally with the print-only mounting bracket of DESIGN §2 (shape/bracket.hpp) as a
// second shell, as `tarsus shape --bracket` writes it.
#include <filesystem>
#include <optional>
#include <string>

#include "tarsus/genome/genome.hpp"
#include "tarsus/shape/bracket.hpp"

namespace tarsus::run {

// What write_leg writes beside the mesh file.
struct LegFiles {
  std::string format = "stl";            // "stl" or "obj"
  // Also the same surface drawn as an SVG picture (front, side and oblique views,
  // shape/mesh_svg.hpp) at path_without_extension + ".svg", titled so; the leg alone.
  std::optional<std::string> svg_title;
  // The mesh file also holds the bracket plate, centred on the grid's top face.
  std::optional<BracketParams> bracket;
  // Also the leg's voxels at path_without_extension + ".voxels.json" (shape/voxel_json.hpp):
  // with them `tarsus evaluate --mesh F.stl --voxels F.voxels.json` evaluates the leg as it
  // was simulated. The STL alone is voxelised again, at voxel centres, and a one-voxel-thin
  // leg's smoothed, decimated surface can miss them (docs/baselines.md).
  bool voxels = false;
};

// Returns false (writing nothing) when the leg has no voxels.
bool write_leg(const std::filesystem::path& path_without_extension, const Genome& genome,
               const LegFiles& files = {});

}  // namespace tarsus::run
