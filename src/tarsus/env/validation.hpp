#pragma once
// Validation cases of the environment models (DESIGN §6), collected by `tarsus validate`.
// Soil: plate sinkage vs Bekker for every preset and plate size, grid convergence,
// elastic unloading, shear saturation vs Mohr–Coulomb, lateral drag vs Rankine.
#include <vector>

#include "tarsus/core/validation.hpp"

namespace tarsus {

std::vector<ValidationCase> env_validation_cases();

}  // namespace tarsus
