#pragma once
// Mesh files for printing and exchange. Meshes are metres inside tarsus; files use the
// unit the caller chooses through `unit_per_m` (default 1000: millimetres, what print
// slicers assume for STL). The OBJ header comment states the unit.
#include <filesystem>
#include <string>

#include "tarsus/shape/mesh.hpp"

namespace tarsus {

inline constexpr double kMillimetresPerMetre = 1000.0;

// Wavefront OBJ text (v/f records, 1-based indices, CCW outward).
std::string mesh_to_obj(const TriangleMesh& mesh, double unit_per_m = kMillimetresPerMetre);
// Binary STL bytes (little-endian: 80-byte header, uint32 count, per facet normal,
// three vertices as float32, uint16 attribute 0).
std::string mesh_to_stl(const TriangleMesh& mesh, double unit_per_m = kMillimetresPerMetre);

// Atomic writers (core/file_io.hpp write_file_atomic).
void write_obj(const std::filesystem::path& path, const TriangleMesh& mesh,
               double unit_per_m = kMillimetresPerMetre);
void write_stl(const std::filesystem::path& path, const TriangleMesh& mesh,
               double unit_per_m = kMillimetresPerMetre);

// Readers: the result is in metres (file coordinates divided by unit_per_m). OBJ: 'v'
// and 'f' records (v, v/vt, v//vn, v/vt/vn, negative indices); polygons are fan-
// triangulated; other records ignored. STL: binary, or ASCII when the text starts with
// "solid" and the size does not match a binary file; vertices with identical
// coordinates are merged. Problems throw InputError naming `source`.
TriangleMesh mesh_from_obj(const std::string& text, const std::string& source = "obj",
                           double unit_per_m = kMillimetresPerMetre);
TriangleMesh mesh_from_stl(const std::string& bytes, const std::string& source = "stl",
                           double unit_per_m = kMillimetresPerMetre);
// By file extension (.obj or .stl, case-insensitive).
TriangleMesh read_mesh_file(const std::string& path, double unit_per_m = kMillimetresPerMetre);

}  // namespace tarsus
