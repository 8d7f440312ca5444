// tarsus stats mannwhitney --x 1,2,3 --y 4,5 [--alternative A] [--method M] [--json]
#include <charconv>
#include <cmath>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "command.hpp"
#include "tarsus/analysis/mann_whitney.hpp"
#include "tarsus/core/error.hpp"

namespace tarsus::cli {
namespace {

std::vector<double> parse_list(const std::string& text, const std::string& flag) {
  std::vector<double> out;
  std::size_t start = 0;
  int index = 0;
  while (start <= text.size()) {
    const std::size_t comma = text.find(',', start);
    const std::size_t end = comma == std::string::npos ? text.size() : comma;
    std::string item = text.substr(start, end - start);
    const auto b = item.find_first_not_of(" \t");
    const auto e = item.find_last_not_of(" \t");
    item = b == std::string::npos ? "" : item.substr(b, e - b + 1);
    double v = 0.0;
    const auto res = std::from_chars(item.data(), item.data() + item.size(), v);
    if (item.empty() || res.ec != std::errc() || res.ptr != item.data() + item.size()) {
      throw InputError(flag, "[" + std::to_string(index) + "]",
                       "'" + item + "' is not a number (expected a comma-separated list)");
    }
    if (!std::isfinite(v))
      throw InputError(flag, "[" + std::to_string(index) + "]", "value is not finite");
    out.push_back(v);
    ++index;
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

struct StatsOptions {
  std::string x, y, alternative = "two-sided", method = "auto";
  bool json = false;
};

void setup(CLI::App& app) {
  auto* stats = app.add_subcommand("stats", "Statistical tests (SciPy conventions)");
  stats->require_subcommand(1);
  auto opt = std::make_shared<StatsOptions>();
  auto* mwu = stats->add_subcommand("mannwhitney", "Mann-Whitney U test of x against y");
  mwu->add_option("--x", opt->x, "first sample, comma-separated")->required();
  mwu->add_option("--y", opt->y, "second sample, comma-separated")->required();
  mwu->add_option("--alternative", opt->alternative, "two-sided | less | greater");
  mwu->add_option("--method", opt->method, "auto | exact | asymptotic");
  mwu->add_flag("--json", opt->json, "print JSON");
  mwu->callback([opt] {
    const auto x = parse_list(opt->x, "--x");
    const auto y = parse_list(opt->y, "--y");
    const auto alt = parse_alternative(opt->alternative, "--alternative");
    const auto method = parse_mwu_method(opt->method, "--method");
    const auto r = mann_whitney_u(x, y, alt, method);
    if (opt->json) {
      nlohmann::json j{{"test", "mannwhitney"},      {"U", r.u},
                       {"p", r.p},                    {"n_x", x.size()},
                       {"n_y", y.size()},             {"alternative", to_string(alt)},
                       {"method", to_string(r.method_used)}, {"ties", r.has_ties}};
      print(j.dump(2) + "\n");
    } else {
      char buf[256];
      std::snprintf(buf, sizeof buf,
                    "Mann-Whitney U (%s, %s): U = %.17g, p = %.17g (n_x = %zu, n_y = %zu)\n",
                    to_string(alt), to_string(r.method_used), r.u, r.p, x.size(), y.size());
      print(buf);
    }
  });
}

TARSUS_COMMAND(120, setup);

}  // namespace
}  // namespace tarsus::cli
