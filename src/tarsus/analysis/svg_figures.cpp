#include "tarsus/analysis/svg_figures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <utility>

#include "tarsus/analysis/html_util.hpp"

namespace tarsus::analysis {

namespace {

constexpr const char* kFont = "Helvetica, Arial, sans-serif";
const char* const kEnvColours[] = {"#b5651d", "#6c757d", "#1f77b4",
                                   "#2ca02c", "#9467bd", "#d62728"};
const std::pair<const char*, const char*> kMetrics[] = {
    {"best", "#1b9e77"}, {"mean", "#7570b3"}, {"worst", "#d95f02"}};

std::string esc(const std::string& s) { return html_escape(s); }

// Coordinates to 0.01 px, numbers on axes to 4 significant digits.
std::string px(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2f", v);
  std::string s = b;
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  return s == "-0" ? "0" : s;
}

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}

// Ticks at 1, 2 or 5 × 10^k covering [lo, hi] with about `target` intervals.
std::vector<double> nice_ticks(double lo, double hi, int target, bool integer) {
  std::vector<double> t;
  if (!(hi > lo)) return {lo};
  const double raw = (hi - lo) / target;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * mag >= raw) {
      step = m * mag;
      break;
    }
  if (integer) step = std::max(1.0, std::round(step));
  for (double v = std::ceil(lo / step - 1e-9) * step; v <= hi + 1e-9 * step; v += step)
    t.push_back(std::abs(v) < 1e-12 * step ? 0.0 : v);
  return t;
}

// Widens [lo, hi] to tick multiples (with a little headroom), never empty.
std::pair<double, double> padded(double lo, double hi) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) return {0.0, 1.0};
  if (hi - lo < 1e-12 * std::max(1.0, std::abs(hi))) {
    const double d = std::max(1e-9, 0.05 * std::abs(hi));
    return {lo - d, hi + d};
  }
  const double m = 0.04 * (hi - lo);
  return {lo - m, hi + m};
}

// One rectangular plot area with linear axes, drawn into an SVG body.
class Axes {
 public:
  Axes(double x0, double y0, double w, double h) : x0_(x0), y0_(y0), w_(w), h_(h) {}
  void set_x(double lo, double hi) { xlo_ = lo, xhi_ = hi; }
  void set_y(double lo, double hi) { ylo_ = lo, yhi_ = hi; }
  double X(double x) const { return x0_ + (x - xlo_) / (xhi_ - xlo_) * w_; }
  double Y(double y) const { return y0_ + h_ - (y - ylo_) / (yhi_ - ylo_) * h_; }

  // Frame, grid, ticks and labels (x ticks omitted when x_ticks is false: categorical).
  void draw(std::ostringstream& s, const std::string& xlabel, const std::string& ylabel,
            bool x_ticks, bool x_integer) const {
    s << "<g font-family=\"" << kFont << "\" font-size=\"11\" fill=\"#333\">\n";
    for (double t : nice_ticks(ylo_, yhi_, 5, false)) {
      s << "<line x1=\"" << px(x0_) << "\" x2=\"" << px(x0_ + w_) << "\" y1=\"" << px(Y(t))
        << "\" y2=\"" << px(Y(t)) << "\" stroke=\"#e5e5e5\"/>";
      s << "<text x=\"" << px(x0_ - 5) << "\" y=\"" << px(Y(t) + 4) << "\" text-anchor=\"end\">"
        << num(t) << "</text>\n";
    }
    if (x_ticks)
      for (double t : nice_ticks(xlo_, xhi_, 6, x_integer)) {
        s << "<line x1=\"" << px(X(t)) << "\" x2=\"" << px(X(t)) << "\" y1=\"" << px(y0_ + h_)
          << "\" y2=\"" << px(y0_ + h_ + 4) << "\" stroke=\"#333\"/>";
        s << "<text x=\"" << px(X(t)) << "\" y=\"" << px(y0_ + h_ + 16)
          << "\" text-anchor=\"middle\">" << num(t) << "</text>\n";
      }
    s << "<rect x=\"" << px(x0_) << "\" y=\"" << px(y0_) << "\" width=\"" << px(w_)
      << "\" height=\"" << px(h_) << "\" fill=\"none\" stroke=\"#333\"/>\n";
    if (!xlabel.empty())
      s << "<text x=\"" << px(x0_ + w_ / 2) << "\" y=\"" << px(y0_ + h_ + 32)
        << "\" text-anchor=\"middle\">" << esc(xlabel) << "</text>\n";
    if (!ylabel.empty())
      s << "<text transform=\"translate(" << px(x0_ - 46) << "," << px(y0_ + h_ / 2)
        << ") rotate(-90)\" text-anchor=\"middle\">" << esc(ylabel) << "</text>\n";
    s << "</g>\n";
  }

  // A line through the finite points; NaN breaks it.
  void line(std::ostringstream& s, const std::vector<double>& x, const std::vector<double>& y,
            const std::string& colour, double width, const std::string& dash = "") const {
    std::string d;
    bool pen = false;
    for (std::size_t i = 0; i < x.size(); ++i) {
      if (!std::isfinite(y[i])) {
        pen = false;
        continue;
      }
      d += (pen ? " L" : " M") + px(X(x[i])) + "," + px(Y(y[i]));
      pen = true;
    }
    if (d.empty()) return;
    s << "<path d=\"" << d.substr(1) << "\" fill=\"none\" stroke=\"" << colour
      << "\" stroke-width=\"" << width << "\" stroke-linejoin=\"round\""
      << (dash.empty() ? "" : " stroke-dasharray=\"" + dash + "\"") << "/>\n";
  }

  // The region between lo and hi, one polygon per run of finite points.
  void band(std::ostringstream& s, const std::vector<double>& x, const std::vector<double>& lo,
            const std::vector<double>& hi, const std::string& colour) const {
    std::size_t i = 0;
    while (i < x.size()) {
      while (i < x.size() && !(std::isfinite(lo[i]) && std::isfinite(hi[i]))) ++i;
      std::size_t j = i;
      while (j < x.size() && std::isfinite(lo[j]) && std::isfinite(hi[j])) ++j;
      if (j > i + 1) {
        std::string d;
        for (std::size_t k = i; k < j; ++k)
          d += (k == i ? "M" : " L") + px(X(x[k])) + "," + px(Y(hi[k]));
        for (std::size_t k = j; k-- > i;) d += " L" + px(X(x[k])) + "," + px(Y(lo[k]));
        s << "<path d=\"" << d << " Z\" fill=\"" << colour
          << "\" fill-opacity=\"0.2\" stroke=\"none\"/>\n";
      }
      i = j;
    }
  }

 private:
  double x0_, y0_, w_, h_;
  double xlo_ = 0, xhi_ = 1, ylo_ = 0, yhi_ = 1;
};

// The figure is widened to fit its title (about 7.5 px per character at 13 px bold).
std::string document(double w, double h, const std::string& title, const std::string& body) {
  w = std::max(w, 7.5 * static_cast<double>(title.size()) + 24);
  std::ostringstream s;
  s << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" << px(w)
    << "\" height=\"" << px(h) << "\" viewBox=\"0 0 " << px(w) << " " << px(h) << "\">\n<title>"
    << esc(title) << "</title>\n"
    << "<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n"
    << "<text x=\"" << px(w / 2) << "\" y=\"18\" text-anchor=\"middle\" font-family=\"" << kFont
    << "\" font-size=\"13\" font-weight=\"bold\" fill=\"#222\">" << esc(title) << "</text>\n"
    << body << "</svg>\n";
  return s.str();
}

// Legend entries in one row below the title.
void legend(std::ostringstream& s, double x, double y,
            const std::vector<std::pair<std::string, std::string>>& items) {
  s << "<g font-family=\"" << kFont << "\" font-size=\"11\" fill=\"#333\">";
  for (const auto& [label, colour] : items) {
    s << "<rect x=\"" << px(x) << "\" y=\"" << px(y - 6) << "\" width=\"16\" height=\"8\" fill=\""
      << colour << "\" fill-opacity=\"0.35\" stroke=\"" << colour << "\"/>";
    s << "<text x=\"" << px(x + 20) << "\" y=\"" << px(y + 2) << "\">" << esc(label) << "</text>";
    x += 28 + 6.5 * static_cast<double>(label.size());
  }
  s << "</g>\n";
}

std::vector<double> means(const std::vector<MeanSe>& v) {
  std::vector<double> o;
  for (const auto& m : v) o.push_back(m.n > 0 ? m.mean : std::numeric_limits<double>::quiet_NaN());
  return o;
}

std::vector<double> shifted(const std::vector<MeanSe>& v, double sign) {
  std::vector<double> o;
  for (const auto& m : v)
    o.push_back(m.n > 1 && std::isfinite(m.se) ? m.mean + sign * m.se
                                               : std::numeric_limits<double>::quiet_NaN());
  return o;
}

void extend(double& lo, double& hi, const std::vector<double>& v) {
  for (double x : v)
    if (std::isfinite(x)) lo = std::min(lo, x), hi = std::max(hi, x);
}

std::string fitness_best_svg(const Comparison& c) {
  const double W = 520, H = 340;
  Axes ax(70, 48, W - 90, H - 100);
  double xlo = 0, xhi = 1, ylo = std::numeric_limits<double>::infinity(), yhi = -ylo;
  for (const auto& k : c.curves) {
    if (!k.generation.empty()) xhi = std::max(xhi, static_cast<double>(k.generation.back()));
    extend(ylo, yhi, shifted(k.best, -1)), extend(ylo, yhi, shifted(k.best, 1)),
        extend(ylo, yhi, means(k.best));
  }
  const auto [a, b] = padded(ylo, yhi);
  ax.set_x(xlo, xhi), ax.set_y(a, b);
  std::ostringstream s;
  ax.draw(s, "generation", "best fitness (lower is better)", true, true);
  std::vector<std::pair<std::string, std::string>> items;
  for (const auto& k : c.curves) {
    const std::string col = env_colour(c.environments, k.env);
    std::vector<double> x(k.generation.begin(), k.generation.end());
    ax.band(s, x, shifted(k.best, -1), shifted(k.best, 1), col);
    ax.line(s, x, means(k.best), col, 2);
    items.emplace_back(k.env + " (" + std::to_string(k.repeat_convergence.size()) + ")", col);
  }
  legend(s, 70, 36, items);
  return document(W, H, "Best fitness per generation, mean ± SE over repeats", s.str());
}

std::string cross_svg(const CrossTable& t) {
  const std::size_t n = t.environments.size();
  const double panel = std::max(170.0, 60.0 + 34.0 * static_cast<double>(n)),
               W = std::max(400.0, 20 + panel * static_cast<double>(n)), H = 340;
  std::ostringstream s;
  std::vector<std::pair<std::string, std::string>> items;
  for (const auto& e : t.environments)
    items.emplace_back("evolved in " + e, env_colour(t.environments, e));
  legend(s, 70, 36, items);
  for (std::size_t j = 0; j < n; ++j) {
    double ylo = 0, yhi = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const MeanSe& m = t.cells[i][j].stats;
      if (m.n > 0) extend(ylo, yhi, {m.mean, m.n > 1 ? m.mean + m.se : m.mean});
    }
    Axes ax(20 + panel * static_cast<double>(j) + 56, 56, panel - 70, H - 130);
    ax.set_x(0, static_cast<double>(n));
    ax.set_y(0, padded(ylo, yhi).second);
    ax.draw(s, "in " + t.environments[j], j == 0 ? "fitness, mean ± SE" : "", false, false);
    for (std::size_t i = 0; i < n; ++i) {
      const CrossCell& cell = t.cells[i][j];
      const std::string col = env_colour(t.environments, cell.origin);
      const double xl = ax.X(static_cast<double>(i) + 0.15),
                   xr = ax.X(static_cast<double>(i) + 0.85);
      if (cell.stats.n > 0) {
        s << "<rect x=\"" << px(xl) << "\" y=\"" << px(ax.Y(cell.stats.mean)) << "\" width=\""
          << px(xr - xl) << "\" height=\"" << px(ax.Y(0) - ax.Y(cell.stats.mean)) << "\" fill=\""
          << col << "\" fill-opacity=\"0.75\""
          << (cell.diagonal ? " stroke=\"#000\" stroke-width=\"1.5\"" : "") << "/>\n";
        if (cell.stats.n > 1 && std::isfinite(cell.stats.se)) {
          const double xm = (xl + xr) / 2, y1 = ax.Y(cell.stats.mean - cell.stats.se),
                       y2 = ax.Y(cell.stats.mean + cell.stats.se);
          s << "<path d=\"M" << px(xm) << "," << px(y1) << " L" << px(xm) << "," << px(y2) << " M"
            << px(xm - 4) << "," << px(y2) << " L" << px(xm + 4) << "," << px(y2)
            << "\" stroke=\"#000\" fill=\"none\"/>\n";
        }
      }
      std::string note = cell.n_rejected ? std::to_string(cell.n_rejected) + " rej." : "";
      if (cell.vs_diagonal && cell.vs_diagonal->p < 0.05) note += note.empty() ? "*" : " *";
      if (!note.empty())
        s << "<text x=\"" << px((xl + xr) / 2) << "\" y=\"" << px(ax.Y(0) - 4)
          << "\" text-anchor=\"middle\" font-family=\"" << kFont
          << "\" font-size=\"10\" fill=\"#000\">" << esc(note) << "</text>\n";
    }
  }
  s << "<text x=\"20\" y=\"" << px(H - 22) << "\" font-family=\"" << kFont
    << "\" font-size=\"10\" fill=\"#555\">"
    << "Outlined: legs evolved in that environment (the diagonal).</text>\n<text x=\"20\" y=\""
    << px(H - 9) << "\" font-family=\"" << kFont << "\" font-size=\"10\" fill=\"#555\">"
    << "* p &lt; 0.05 against it (Mann–Whitney U, two-sided); rej.: rejected there.</text>\n";
  return document(W, H, "Cross-evaluation: best legs in every environment", s.str());
}

std::string voxel_counts_svg(const Morphology& m) {
  const std::size_t n = m.environments.size();
  const double W = std::max(320.0, 120.0 + 90.0 * static_cast<double>(n)), H = 320;
  double ylo = std::numeric_limits<double>::infinity(), yhi = -ylo;
  for (int v : m.voxel_counts) extend(ylo, yhi, {static_cast<double>(v)});
  Axes ax(70, 40, W - 90, H - 90);
  const auto [a, b] = padded(ylo, yhi);
  ax.set_x(0, static_cast<double>(n)), ax.set_y(a, b);
  std::ostringstream s;
  ax.draw(s, "", "occupied voxels", false, false);
  for (std::size_t e = 0; e < n; ++e) {
    const std::string col = env_colour(m.environments, m.environments[e]);
    const double xc = ax.X(static_cast<double>(e) + 0.5);
    int k = 0;
    for (std::size_t i = 0; i < m.labels.size(); ++i)
      if (m.env_of[i] == m.environments[e]) {
        const double jitter = ((k++ % 5) - 2) * 4.0;
        s << "<circle cx=\"" << px(xc + jitter) << "\" cy=\"" << px(ax.Y(m.voxel_counts[i]))
          << "\" r=\"3.5\" fill=\"" << col << "\" fill-opacity=\"0.7\"><title>" << esc(m.labels[i])
          << ": " << m.voxel_counts[i] << "</title></circle>\n";
      }
    const MeanSe& ms = m.voxel_count_by_env[e];
    if (ms.n > 0) {
      s << "<path d=\"M" << px(xc - 18) << "," << px(ax.Y(ms.mean)) << " L" << px(xc + 18) << ","
        << px(ax.Y(ms.mean)) << "\" stroke=\"#000\" stroke-width=\"2\"/>\n";
      if (ms.n > 1 && std::isfinite(ms.se))
        s << "<path d=\"M" << px(xc) << "," << px(ax.Y(ms.mean - ms.se)) << " L" << px(xc) << ","
          << px(ax.Y(ms.mean + ms.se)) << "\" stroke=\"#000\"/>\n";
    }
    s << "<text x=\"" << px(xc) << "\" y=\"" << px(ax.Y(a) + 16)
      << "\" text-anchor=\"middle\" font-family=\"" << kFont << "\" font-size=\"11\">"
      << esc(m.environments[e]) << "</text>\n";
  }
  return document(W, H, "Occupied voxels of the best legs (bar: mean ± SE)", s.str());
}

// A leg × leg matrix as a heatmap, white (lo) to dark blue (hi), the value in each cell.
std::string heatmap_svg(const Matrix& v, const std::vector<std::string>& labels, double lo,
                        double hi, const std::string& title, const std::string& unit) {
  const std::size_t n = labels.size();
  const double cell = n <= 12 ? 34.0 : std::max(8.0, 420.0 / static_cast<double>(n));
  std::size_t longest = 0;
  for (const auto& l : labels) longest = std::max(longest, l.size());
  // Column labels are rotated 60°: they reach about 0.5 · 6 px per character to the right.
  const double left = 110, top = 40,
               W = left + cell * static_cast<double>(n) + 20 + 3.0 * static_cast<double>(longest),
               H = top + cell * static_cast<double>(n) + 20 + 5.5 * static_cast<double>(longest);
  std::ostringstream s;
  s << "<g font-family=\"" << kFont << "\" font-size=\"10\">\n";
  for (std::size_t i = 0; i < n; ++i) {
    s << "<text x=\"" << px(left - 4) << "\" y=\""
      << px(top + cell * (static_cast<double>(i) + 0.5) + 3) << "\" text-anchor=\"end\">"
      << esc(labels[i]) << "</text>";
    const double xl = left + cell * (static_cast<double>(i) + 0.5),
                 yl = top + cell * static_cast<double>(n) + 4;
    s << "<text transform=\"translate(" << px(xl + 3) << "," << px(yl) << ") rotate(60)\">"
      << esc(labels[i]) << "</text>\n";
    for (std::size_t j = 0; j < n; ++j) {
      const double x = v[i][j],
                   f = std::isfinite(x) ? std::clamp((x - lo) / (hi - lo), 0.0, 1.0) : 0.0;
      const int r = static_cast<int>(std::lround(255 - f * (255 - 8))),
                g = static_cast<int>(std::lround(255 - f * (255 - 48))),
                b = static_cast<int>(std::lround(255 - f * (255 - 107)));
      char fill[16];
      std::snprintf(fill, sizeof fill, "#%02x%02x%02x", r, g, b);
      s << "<rect x=\"" << px(left + cell * static_cast<double>(j)) << "\" y=\""
        << px(top + cell * static_cast<double>(i)) << "\" width=\"" << px(cell) << "\" height=\""
        << px(cell) << "\" fill=\"" << (std::isfinite(x) ? fill : "#dddddd")
        << "\" stroke=\"#fff\" stroke-width=\"0.5\"><title>" << esc(labels[i]) << " / "
        << esc(labels[j]) << ": " << num(x) << unit << "</title></rect>";
      if (cell >= 30 && std::isfinite(x)) {
        char t[16];
        std::snprintf(t, sizeof t, hi > 10 ? "%.0f" : "%.2f", x);
        s << "<text x=\"" << px(left + cell * (static_cast<double>(j) + 0.5)) << "\" y=\""
          << px(top + cell * (static_cast<double>(i) + 0.5) + 3)
          << "\" text-anchor=\"middle\" fill=\"" << (f > 0.55 ? "#fff" : "#000") << "\">" << t
          << "</text>";
      }
    }
    s << "\n";
  }
  s << "</g>\n";
  return document(W, H, title, s.str());
}

}  // namespace

std::string env_colour(const std::vector<std::string>& environments, const std::string& env) {
  const auto it = std::find(environments.begin(), environments.end(), env);
  const std::size_t k =
      it == environments.end() ? 0 : static_cast<std::size_t>(it - environments.begin());
  return kEnvColours[k % (sizeof kEnvColours / sizeof kEnvColours[0])];
}

std::string fitness_svg(const FitnessCurves& c, const std::string& title) {
  const double W = 520, H = 340;
  Axes ax(70, 48, W - 90, H - 100);
  double ylo = std::numeric_limits<double>::infinity(), yhi = -ylo;
  const std::vector<MeanSe>* series[] = {&c.best, &c.mean, &c.worst};
  for (const auto* m : series)
    extend(ylo, yhi, means(*m)), extend(ylo, yhi, shifted(*m, -1)),
        extend(ylo, yhi, shifted(*m, 1));
  const auto [a, b] = padded(ylo, yhi);
  ax.set_x(c.generation.empty() ? 0 : c.generation.front(),
           c.generation.size() < 2 ? 1 : static_cast<double>(c.generation.back()));
  ax.set_y(a, b);
  std::ostringstream s;
  ax.draw(s, "generation", "fitness (lower is better)", true, true);
  const std::vector<double> x(c.generation.begin(), c.generation.end());
  std::vector<std::pair<std::string, std::string>> items;
  for (int k = 0; k < 3; ++k) {
    ax.band(s, x, shifted(*series[k], -1), shifted(*series[k], 1), kMetrics[k].second);
    ax.line(s, x, means(*series[k]), kMetrics[k].second, 2);
    items.emplace_back(std::string(kMetrics[k].first) + " ± SE", kMetrics[k].second);
  }
  // A curve still moving at its last generation has no convergence point to mark: the
  // legend says so instead (as the text's "15 (still improving)" and the report's title).
  if (still_improving(c)) {
    items.emplace_back("still improving at g " + std::to_string(c.convergence_generation), "#999999");
  } else if (c.convergence_generation >= 0 && !c.generation.empty()) {
    const double g = c.convergence_generation;
    s << "<path d=\"M" << px(ax.X(g)) << "," << px(ax.Y(b)) << " L" << px(ax.X(g)) << ","
      << px(ax.Y(a)) << "\" stroke=\"#999\" stroke-dasharray=\"4 3\"/>\n";
    items.emplace_back("converged (g " + std::to_string(c.convergence_generation) + ")", "#999999");
  }
  legend(s, 70, 36, items);
  return document(W, H, title, s.str());
}

std::vector<SvgFigure> report_figures(const Comparison& c) {
  std::vector<SvgFigure> out;
  for (const auto& k : c.curves)
    out.push_back({"fitness_" + file_safe(k.env) + ".svg",
                   "Fitness per generation in " + k.env +
                       ": best, mean and worst of the survivors, mean ± SE over " +
                       std::to_string(k.repeat_convergence.size()) + " repeat(s).",
                   fitness_svg(k, "Fitness per generation: " + k.env)});
  out.push_back(
      {"fitness_best.svg", "Mean best fitness of every environment, ± SE.", fitness_best_svg(c)});
  if (!c.cross.environments.empty())
    out.push_back(
        {"cross_evaluation.svg",
         "Cross-evaluation: mean fitness ± SE of each origin's best legs in each environment.",
         cross_svg(c.cross)});
  const Morphology& m = c.morphology;
  if (!m.labels.empty()) {
    out.push_back({"voxel_counts.svg", "Occupied voxels of the best legs by environment.",
                   voxel_counts_svg(m)});
    out.push_back({"voxel_agreement.svg",
                   "Voxel agreement (% of cells both full or both empty), leg × leg.",
                   heatmap_svg(m.agreement_percent, m.labels, 0, 100, "Voxel agreement %", " %")});
    out.push_back({"reeb_similarity.svg",
                   "Reeb-graph similarity SIM (Hilaga et al. 2001), leg × leg.",
                   heatmap_svg(m.reeb, m.labels, 0, 1, "Reeb-graph similarity (SIM)", "")});
  }
  return out;
}

}  // namespace tarsus::analysis
