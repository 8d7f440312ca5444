#include "tarsus/core/error.hpp"

#include <charconv>
#include <cmath>

namespace tarsus {

namespace {
std::string compose(const std::string& source, const std::string& field,
                    const std::string& problem) {
  std::string out;
  if (!source.empty()) out += source + ": ";
  if (!field.empty()) out += "field '" + field + "': ";
  out += problem;
  return out;
}
}  // namespace

InputError::InputError(std::string source, std::string field, std::string problem)
    : std::runtime_error(compose(source, field, problem)),
      source_(std::move(source)),
      field_(std::move(field)),
      problem_(std::move(problem)) {}

InputError::InputError(std::string message)
    : std::runtime_error(message), problem_(std::move(message)) {}

InputError InputError::with_source(const std::string& source) const {
  if (field_.empty() && source_.empty()) return InputError(source, "", problem_);
  return InputError(source, field_, problem_);
}

std::string format_number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof(buf), v);
  return std::string(buf, res.ptr);
}

}  // namespace tarsus
