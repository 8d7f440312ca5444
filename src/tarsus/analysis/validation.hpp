#pragma once
#include <vector>

#include "tarsus/core/validation.hpp"

namespace tarsus {

// Mann–Whitney U against SciPy's published docstring values (REFERENCES.md, Statistics).
std::vector<ValidationCase> analysis_validation_cases();

}  // namespace tarsus
