#pragma once
// Reading configs/robot/*.toml and configs/gait/*.toml (toml++). Every field is optional
// (the default is DESIGN §3's), every given field is validated, and unknown keys are
// errors; a bad value throws InputError(file, "table.key", "value ... allowed range").
// Angles are given in degrees in the files and held in radians.
#include <string>

#include "tarsus/robot/gait.hpp"
#include "tarsus/robot/leg_model.hpp"

namespace tarsus {

// section: "" reads the whole file (configs/robot/*.toml); "robot" reads the [robot]
// table of a run configuration (the same keys one level down; absent = defaults).
LegModel leg_model_from_toml(const std::string& text, const std::string& source,
                             const std::string& section = "");
LegModel load_leg_model(const std::string& path);

Gait gait_from_toml(const std::string& text, const std::string& source,
                    const std::string& section = "");
Gait load_gait(const std::string& path);

// Checks that the gait stays inside the model's joint range and speed limits; throws
// InputError(source, field, ...) otherwise.
void check_gait_against_model(const Gait& gait, const LegModel& model, const std::string& source);

// The --robot / --gait flags of a command: each file read when its path is non-empty (else
// model and gait keep their values), then the gait checked against the model, naming the
// robot file or "--robot (defaults)".
void load_robot_and_gait(const std::string& robot_path, const std::string& gait_path,
                         LegModel& model, Gait& gait);

}  // namespace tarsus
