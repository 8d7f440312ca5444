#include "command.hpp"

#include <algorithm>
#include <iostream>
#include <utility>
#include <vector>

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

}  // namespace tarsus::cli
