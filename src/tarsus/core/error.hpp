#pragma once
// Error vocabulary. InputError is the user's fault (exit code 2): it names the source
// (file or flag), the field, the offending value and what is allowed. Anything else that
// escapes to main is an internal failure (exit code 1).
#include <stdexcept>
#include <string>

namespace tarsus {

class InputError : public std::runtime_error {
 public:
  // source: file path or "--flag"; field: dotted path inside it ("splines[2].thickness");
  // problem: what is wrong, including the value and the allowed range.
  InputError(std::string source, std::string field, std::string problem);
  explicit InputError(std::string message);

  const std::string& source() const { return source_; }
  const std::string& field() const { return field_; }
  const std::string& problem() const { return problem_; }

  // A copy of this error with the source filled in (used when a parser that does not know
  // the file name is called by one that does).
  InputError with_source(const std::string& source) const;

 private:
  std::string source_;
  std::string field_;
  std::string problem_;
};

// Formats a double for messages: shortest round-trip form, "nan", "inf".
std::string format_number(double v);

}  // namespace tarsus
