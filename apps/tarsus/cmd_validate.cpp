// tarsus validate [--quick] [--json] [--filter TEXT]
// Runs every registered validation case (DESIGN §6) and prints a table: case, quantity,
// measured, reference, error, tolerance, pass. Exit status: 0 when every result passes,
// 1 when any fails (so scripts and CI can gate on it); the table is printed either way.
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "command.hpp"
#include "tarsus/analysis/validation.hpp"
#include "tarsus/core/validation.hpp"
#include "tarsus/env/fluid/validation.hpp"
#include "tarsus/env/gravel/validation.hpp"
#include "tarsus/env/validation.hpp"
#include "tarsus/fea/validation.hpp"

namespace tarsus::cli {
namespace {

struct ValidateOptions {
  bool quick = false, json = false;
  std::string filter;
};

std::vector<ValidationCase> all_cases() {
  std::vector<ValidationCase> cases;
  auto add = [&](std::vector<ValidationCase> more) {
    for (auto& c : more) cases.push_back(std::move(c));
  };
  add(fea::fea_validation_cases());
  add(env_validation_cases());
  add(gravel::gravel_validation_cases());
  add(fluid::fluid_validation_cases());
  add(analysis_validation_cases());
  // gravel and fluid cases go here when those modules exist.
  return cases;
}

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.5g", v);
  return buf;
}

int run_validate(const ValidateOptions& o) {
  nlohmann::json rows = nlohmann::json::array();
  std::ostringstream table;
  char line[512];
  std::snprintf(line, sizeof(line), "%-44s %-32s %12s %12s %9s %9s %s\n", "case", "quantity",
                "measured", "reference", "error", "tol", "pass");
  table << line;
  int failed = 0, total = 0;
  for (const ValidationCase& c : all_cases()) {
    if (o.quick && !c.quick) continue;
    if (!o.filter.empty() && c.name.find(o.filter) == std::string::npos) continue;
    std::vector<ValidationResult> results;
    try {
      results = c.run();
    } catch (const std::exception& e) {
      ValidationResult r;
      r.name = c.name;
      r.quantity = "(case failed to run)";
      r.note = e.what();
      results.push_back(r);
    }
    for (const ValidationResult& r : results) {
      ++total;
      failed += r.pass ? 0 : 1;
      std::snprintf(line, sizeof(line), "%-44s %-32s %12s %12s %9s %9s %s\n", r.name.c_str(),
                    r.quantity.c_str(), num(r.measured).c_str(), num(r.reference).c_str(),
                    num(r.error).c_str(), num(r.tolerance).c_str(), r.pass ? "yes" : "NO");
      table << line;
      rows.push_back({{"case", r.name},        {"module", c.module},
                      {"quantity", r.quantity}, {"measured", r.measured},
                      {"reference", r.reference}, {"error", r.error},
                      {"tolerance", r.tolerance}, {"pass", r.pass},
                      {"reference_source", r.reference_source}, {"note", r.note}});
    }
  }
  if (o.json) {
    nlohmann::json j;
    j["results"] = rows;
    j["total"] = total;
    j["failed"] = failed;
    j["quick"] = o.quick;
    print(j.dump(2) + "\n");
  } else {
    table << total - failed << " of " << total << " results within tolerance\n";
    print(table.str());
  }
  return failed == 0 ? 0 : 1;
}

void setup(CLI::App& app) {
  auto* cmd = app.add_subcommand("validate", "Run the validation suite against references");
  auto o = std::make_shared<ValidateOptions>();
  cmd->add_flag("--quick", o->quick, "only the quick cases");
  cmd->add_flag("--json", o->json, "print JSON");
  cmd->add_option("--filter", o->filter, "only cases whose name contains this text");
  cmd->callback([o] {
    const int rc = run_validate(*o);
    if (rc != 0) {  // a failed case is not an input error: exit 1 after the table is out
      std::cout.flush();
      std::exit(1);
    }
  });
}

}  // namespace

TARSUS_COMMAND(110, setup);

}  // namespace tarsus::cli
