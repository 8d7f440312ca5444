#include "command.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>
#include <utility>
#include <vector>

#include "tarsus/core/error.hpp"
#include "tarsus/core/file_io.hpp"

namespace tarsus::cli {

namespace {
std::vector<std::pair<int, CommandSetup>>& registry() {
  static std::vector<std::pair<int, CommandSetup>> r;
  return r;
}
}  // namespace

Registrar::Registrar(int order, CommandSetup setup) {
  registry().emplace_back(order, std::move(setup));
}

void setup_all(CLI::App& app) {
  auto& r = registry();
  std::stable_sort(r.begin(), r.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  for (auto& [order, setup] : r) setup(app);
}

void print(const std::string& text) { std::cout << text; }

void progress_line(const std::string& line) { std::cerr << line << std::endl; }

std::optional<std::vector<double>> parse_number_list(const std::string& text) {
  if (text.empty() || text.back() == ',') return std::nullopt;
  std::vector<double> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    std::size_t used = 0;
    double x = 0.0;
    try {
      x = std::stod(item, &used);
    } catch (const std::exception&) {
      return std::nullopt;
    }
    if (used == 0 || used != item.size() || !std::isfinite(x)) return std::nullopt;
    out.push_back(x);
  }
  return out;
}

std::optional<BracketParams> bracket_option(bool bracket, const std::string& bracket_config) {
  BracketParams params;
  if (!bracket_config.empty()) params = bracket_params_from_toml(read_text_file(bracket_config), bracket_config);
  if (!bracket_config.empty() && !bracket) throw InputError("--bracket-config", "", "given without --bracket");
  if (!bracket) return std::nullopt;
  return params;
}

}  // namespace tarsus::cli
