#pragma once
// EvaluationRecord ↔ JSON for the experiment store. Timing fields are left out of the
// JSON (they are stored in their own columns) so stored results are bit-for-bit
// reproducible. Non-finite numbers are written as null and read back as +inf (fitness)
// or NaN (others).
#include <string>

#include "tarsus/sim/evaluation_record.hpp"

namespace tarsus::run {

std::string record_to_json(const EvaluationRecord& r);
// Throws std::runtime_error on malformed input (the store is written by tarsus only).
EvaluationRecord record_from_json(const std::string& text);
std::string status_name(EvalStatus s);

}  // namespace tarsus::run
