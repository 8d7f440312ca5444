#include "tarsus/shape/mass_properties.hpp"

namespace tarsus {

namespace {

// From volume V, first moment ∫x dV and second moment S = ∫x xᵀ dV about the origin.
MassProperties finish(double volume, const Vec3& first, const Mat3& second, double density) {
  MassProperties mp;
  mp.volume_m3 = volume;
  mp.mass_kg = density * volume;
  if (volume <= 0.0) return mp;
  mp.com_m = first / volume;
  // Parallel axis: S_c = S − V·c cᵀ; inertia I = ρ (tr(S_c)·1 − S_c).
  const Mat3 sc = second - volume * mp.com_m * mp.com_m.transpose();
  mp.inertia_kgm2 = density * (sc.trace() * Mat3::Identity() - sc);
  return mp;
}

}  // namespace

MassProperties mass_properties(const TriangleMesh& mesh, double density) {
  if (mesh.vertices.empty()) return {};
  // Reference point near the mesh for accuracy.
  Vec3 ref = Vec3::Zero();
  for (const Vec3& p : mesh.vertices) ref += p;
  ref /= static_cast<double>(mesh.vertices.size());
  double volume = 0.0;
  Vec3 first = Vec3::Zero();
  Mat3 second = Mat3::Zero();
  for (const auto& t : mesh.triangles) {
    const Vec3 a = mesh.vertices[t[0]] - ref;
    const Vec3 b = mesh.vertices[t[1]] - ref;
    const Vec3 c = mesh.vertices[t[2]] - ref;
    // Signed tetrahedron (ref, a, b, c): V = a·(b×c)/6; ∫x dV = V (a+b+c)/4;
    // ∫x xᵀ dV = V/20 (a aᵀ + b bᵀ + c cᵀ + s sᵀ), s = a + b + c (vertex 0 at the origin).
    const double v = a.dot(b.cross(c)) / 6.0;
    const Vec3 s = a + b + c;
    volume += v;
    first += v * s / 4.0;
    second += (v / 20.0) * (a * a.transpose() + b * b.transpose() + c * c.transpose() +
                            s * s.transpose());
  }
  MassProperties mp = finish(volume, first, second, density);
  mp.com_m += ref;
  return mp;
}

MassProperties mass_properties(const VoxelGrid& g, double density) {
  const double h = g.voxel_size_m();
  const double cube = h * h * h;
  double volume = 0.0;
  Vec3 first = Vec3::Zero();
  Mat3 second = Mat3::Zero();
  for (int j = 0; j < g.ny(); ++j)
    for (int k = 0; k < g.nz(); ++k)
      for (int i = 0; i < g.nx(); ++i) {
        if (!g.at(i, j, k)) continue;
        const Vec3 c((i + 0.5) * h, (j + 0.5) * h, (k + 0.5) * h);
        volume += cube;
        first += cube * c;
        // A cube about its own centre: ∫x xᵀ dV = h⁵/12 · 1.
        second += cube * (c * c.transpose()) + (cube * h * h / 12.0) * Mat3::Identity();
      }
  return finish(volume, first, second, density);
}

}  // namespace tarsus
