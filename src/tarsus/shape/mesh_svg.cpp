#include "tarsus/shape/mesh_svg.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <numeric>
#include <sstream>
#include <vector>

namespace tarsus {

namespace {

constexpr double kEnvelopeMm[3] = {80.0, 160.0, 80.0};

std::string esc(const std::string& s) {
  std::string o;
  for (char c : s)
    o += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : std::string(1, c);
  return o;
}

std::string fmt(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f", v);
  return b;
}

// An orthographic view: `toward` points from the leg to the viewer; screen u (right) =
// e_u·p, v (down the page) = e_v·p, with e_u = toward × ŷ normalised and e_v = e_u × toward,
// so that e_u × e_v = −toward (right × down = into the page: the picture is not mirrored)
// and +y (down the leg) runs down the page.
struct View {
  Vec3 toward, e_u, e_v;
  const char* label;
  double u_lo = 0, u_hi = 0, v_lo = 0, v_hi = 0;  // envelope's extent on screen, mm
};

View make_view(const Vec3& toward, const char* label) {
  View w;
  w.toward = toward.normalized();
  w.e_u = w.toward.cross(Vec3(0, 1, 0)).normalized();
  w.e_v = w.e_u.cross(w.toward);
  w.label = label;
  w.u_lo = w.v_lo = 1e300;
  w.u_hi = w.v_hi = -1e300;
  for (int c = 0; c < 8; ++c) {
    const Vec3 p((c & 1) * kEnvelopeMm[0], ((c >> 1) & 1) * kEnvelopeMm[1],
                 ((c >> 2) & 1) * kEnvelopeMm[2]);
    w.u_lo = std::min(w.u_lo, w.e_u.dot(p));
    w.u_hi = std::max(w.u_hi, w.e_u.dot(p));
    w.v_lo = std::min(w.v_lo, w.e_v.dot(p));
    w.v_hi = std::max(w.v_hi, w.e_v.dot(p));
  }
  return w;
}

// Draws `view` with the envelope's screen box at (ox, oy) px, k px per mm.
void draw_view(std::ostringstream& s, const TriangleMesh& m, const View& view, double ox, double oy,
               double k) {
  auto X = [&](const Vec3& p) { return ox + k * (view.e_u.dot(p) - view.u_lo); };
  auto Y = [&](const Vec3& p) { return oy + k * (view.e_v.dot(p) - view.v_lo); };
  // The envelope's 12 edges, dashed, and the joint axis point (40, 0, 40) mm.
  for (int c = 0; c < 8; ++c)
    for (int a = 0; a < 3; ++a) {
      if (c & (1 << a)) continue;
      const Vec3 p((c & 1) * kEnvelopeMm[0], ((c >> 1) & 1) * kEnvelopeMm[1],
                   ((c >> 2) & 1) * kEnvelopeMm[2]);
      Vec3 q = p;
      q[a] = kEnvelopeMm[a];
      s << "<line x1=\"" << fmt(X(p)) << "\" y1=\"" << fmt(Y(p)) << "\" x2=\"" << fmt(X(q))
        << "\" y2=\"" << fmt(Y(q)) << "\" stroke=\"#c8c8c8\" stroke-dasharray=\"4 3\"/>\n";
    }
  const double width = k * (view.u_hi - view.u_lo), height = k * (view.v_hi - view.v_lo);
  s << "<text x=\"" << fmt(ox + 0.5 * width) << "\" y=\"" << fmt(oy + height + 16)
    << "\" text-anchor=\"middle\" font-size=\"12\">" << view.label << "</text>\n";

  const Vec3 light = Vec3(-0.4, -0.6, 0.7).normalized();  // (u right, v down, toward viewer)
  struct Face {
    double depth, shade;
    std::array<Vec3, 3> p;  // mm, world
  };
  std::vector<Face> faces;
  faces.reserve(m.triangles.size());
  for (const auto& t : m.triangles) {
    Face f{};
    for (int c = 0; c < 3; ++c) f.p[c] = 1e3 * m.vertices[static_cast<std::size_t>(t[c])];
    const Vec3 n = (f.p[1] - f.p[0]).cross(f.p[2] - f.p[0]);  // outward (CCW from outside)
    const double len = n.norm();
    if (len <= 0.0 || n.dot(view.toward) <= 0.0) continue;  // degenerate or facing away
    const Vec3 un = n / len;
    f.depth = view.toward.dot(f.p[0] + f.p[1] + f.p[2]) / 3.0;
    f.shade = 0.3 + 0.7 * std::max(0.0, light.dot(Vec3(un.dot(view.e_u), un.dot(view.e_v),
                                                       un.dot(view.toward))));
    faces.push_back(f);
  }
  std::vector<std::size_t> order(faces.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return faces[a].depth < faces[b].depth; });
  for (std::size_t i : order) {
    const Face& f = faces[i];
    const int g = static_cast<int>(std::lround(60.0 + 170.0 * f.shade));
    char colour[16];
    std::snprintf(colour, sizeof colour, "#%02x%02x%02x", g - 10, g, std::min(255, g + 15));
    s << "<polygon points=\"";
    for (int c = 0; c < 3; ++c) s << (c ? " " : "") << fmt(X(f.p[c])) << "," << fmt(Y(f.p[c]));
    s << "\" fill=\"" << colour << "\" stroke=\"" << colour << "\" stroke-width=\"0.4\"/>\n";
  }
  const Vec3 axis(40.0, 0.0, 40.0);
  s << "<circle cx=\"" << fmt(X(axis)) << "\" cy=\"" << fmt(Y(axis))
    << "\" r=\"3\" fill=\"#c33\"/>\n";
}

}  // namespace

std::string mesh_svg(const TriangleMesh& mesh, const MeshSvgOptions& opt) {
  const double k = opt.px_per_mm, margin = 12.0, gap = 24.0;
  // Front: viewer at −z sees +x (the sweep) to the right. Side: viewer at +x sees +z to the
  // right. Oblique: azimuth 35° from the front toward +x, 25° from above (−y).
  const double az = 35.0 * std::numbers::pi / 180.0, el = 25.0 * std::numbers::pi / 180.0;
  const std::array<View, 3> views{
      make_view(Vec3(0, 0, -1), "front: sweep (+x) →"),
      make_view(Vec3(1, 0, 0), "side: seen from +x"),
      make_view(Vec3(std::sin(az) * std::cos(el), -std::sin(el), -std::cos(az) * std::cos(el)),
                "oblique")};
  const double top = margin + (opt.title.empty() ? 0.0 : 22.0);
  double w = 2 * margin, h_views = 0.0;
  for (const View& v : views) {
    w += k * (v.u_hi - v.u_lo);
    h_views = std::max(h_views, k * (v.v_hi - v.v_lo));
  }
  w += gap * (views.size() - 1);
  const double h = top + h_views + 24.0 + margin;
  std::ostringstream s;
  s << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" "
       "version=\"1.1\" width=\""
    << fmt(w) << "\" height=\"" << fmt(h) << "\" viewBox=\"0 0 " << fmt(w) << " " << fmt(h)
    << "\" font-family=\"Helvetica, Arial, sans-serif\">\n";
  if (!opt.title.empty()) s << "<title>" << esc(opt.title) << "</title>\n";
  if (!opt.description.empty()) s << "<desc>" << esc(opt.description) << "</desc>\n";
  s << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  if (!opt.title.empty())
    s << "<text x=\"" << fmt(margin) << "\" y=\"" << fmt(margin + 12)
      << "\" font-size=\"14\" font-weight=\"bold\">" << esc(opt.title) << "</text>\n";
  double x = margin;
  for (const View& v : views) {
    draw_view(s, mesh, v, x, top + (h_views - k * (v.v_hi - v.v_lo)), k);
    x += k * (v.u_hi - v.u_lo) + gap;
  }
  s << "</svg>\n";
  return s.str();
}

}  // namespace tarsus
