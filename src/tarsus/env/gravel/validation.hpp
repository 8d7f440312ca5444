#pragma once
// Validation cases of the gravel DEM (DESIGN §6), collected by `tarsus validate`:
// Hertz resting overlap, restitution of a bounce, angle of repose (30–45°), plate drag
// vs depth (exponent) and vs resistive force theory (Li et al. 2013) with ζ from a
// vertical intrusion, and insensitivity of the drag to 2× changes of E and dt.
#include <vector>

#include "tarsus/core/validation.hpp"

namespace tarsus::gravel {

std::vector<ValidationCase> gravel_validation_cases();

}  // namespace tarsus::gravel
