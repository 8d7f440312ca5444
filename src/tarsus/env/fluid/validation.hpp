#pragma once
// Validation cases of the SPH water model (DESIGN §6), collected by `tarsus validate`:
// resting-column pressure profile, hydrostatic gradient and buoyancy (Archimedes),
// dam-break front (Martin & Moyce 1952), plate drag (C_d of a square plate). The resting
// column and the dam break take seconds of processor time and are `quick`; the submerged
// box and the plate drag take minutes.
#include <vector>

#include "tarsus/core/validation.hpp"

namespace tarsus::fluid {

std::vector<ValidationCase> fluid_validation_cases();

}  // namespace tarsus::fluid
