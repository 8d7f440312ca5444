#include "tarsus/run/leg_export.hpp"

#include "tarsus/core/file_io.hpp"
#include "tarsus/shape/mesh_io.hpp"
#include "tarsus/shape/mesh_svg.hpp"
#include "tarsus/shape/surface.hpp"
#include "tarsus/shape/voxel_json.hpp"
#include "tarsus/shape/voxelize.hpp"

namespace tarsus::run {

bool write_leg(const std::filesystem::path& base, const Genome& genome, const LegFiles& files) {
  const VoxelizeResult v = voxelize(genome);
  if (v.grid.count() == 0) return false;
  const SurfaceResult s = build_surface(v.grid);
  if (s.mesh.empty()) return false;
  auto beside = [&](const std::string& ext) {
    std::filesystem::path p = base;
    p += ext;
    return p;
  };
  const TriangleMesh print_mesh = files.bracket ? with_bracket(s.mesh, *files.bracket, v.grid) : s.mesh;
  if (files.format == "obj")
    write_obj(beside(".obj"), print_mesh);
  else
    write_stl(beside(".stl"), print_mesh);
  if (files.svg_title) {
    MeshSvgOptions o;
    o.title = *files.svg_title;
    write_file_atomic(beside(".svg"), mesh_svg(s.mesh, o));
  }
  if (files.voxels) write_file_atomic(beside(".voxels.json"), voxel_grid_to_json(v.grid));
  return true;
}

}  // namespace tarsus::run
