#pragma once
// Validation cases of the SPH water model (DESIGN §6), collected by `tarsus validate`:
// hydrostatic gradient and buoyancy (Archimedes), dam-break front (Martin & Moyce 1952),
// plate drag (C_d of a square plate). All cost tens of seconds to minutes of CPU: only the
// dam break is `quick`.
#include <vector>

#include "tarsus/core/validation.hpp"

namespace tarsus::fluid {

std::vector<ValidationCase> fluid_validation_cases();

}  // namespace tarsus::fluid
