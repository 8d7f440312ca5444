#pragma once
// The validation-suite vocabulary (DESIGN §6). Each model module exposes its cases as
//   std::vector<tarsus::ValidationCase> <module>_validation_cases();
// declared in "tarsus/<module>/validation.hpp", next to the model it checks;
// `tarsus validate` (apps/tarsus/cmd_validate.cpp) collects them explicitly (no static
// self-registration: the linker drops unreferenced objects from static libraries).
#include <functional>
#include <string>
#include <vector>

namespace tarsus {

struct ValidationResult {
  std::string name;       // e.g. "soil/plate-sinkage/dry-sand/0.10m"
  std::string quantity;   // what was measured, with unit: "sinkage_m"
  double measured = 0.0;
  double reference = 0.0;
  double error = 0.0;      // relative |measured − reference| / |reference| unless noted
  double tolerance = 0.0;  // same measure as error
  bool pass = false;
  std::string reference_source;  // "Bekker 1969 (REFERENCES.md, Soil)"
  std::string note;
};

struct ValidationCase {
  std::string name;
  std::string module;
  bool quick = true;  // included in `tarsus validate --quick`
  std::function<std::vector<ValidationResult>()> run;
};

// Builds a result from measured/reference with relative error and a pass flag.
inline ValidationResult make_relative_result(std::string name, std::string quantity,
                                             double measured, double reference, double tolerance,
                                             std::string source, std::string note = {}) {
  ValidationResult r;
  r.name = std::move(name);
  r.quantity = std::move(quantity);
  r.measured = measured;
  r.reference = reference;
  r.error = reference != 0.0 ? (measured - reference) / reference : measured - reference;
  if (r.error < 0) r.error = -r.error;
  r.tolerance = tolerance;
  r.pass = r.error <= tolerance;
  r.reference_source = std::move(source);
  r.note = std::move(note);
  return r;
}

// A result whose measured value is itself the error (an RMS or maximum relative error
// computed by the case): reference 0, error = measured.
inline ValidationResult make_error_result(std::string name, std::string quantity,
                                          double measured_error, double tolerance,
                                          std::string source, std::string note = {}) {
  ValidationResult r;
  r.name = std::move(name);
  r.quantity = std::move(quantity);
  r.measured = measured_error;
  r.reference = 0.0;
  r.error = measured_error;
  r.tolerance = tolerance;
  r.pass = r.error <= tolerance;
  r.reference_source = std::move(source);
  r.note = std::move(note);
  return r;
}

}  // namespace tarsus
