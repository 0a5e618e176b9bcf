// Internal: the checks of ValidateRig, with the way a field is named left to the caller (the YAML
// reader adds line numbers).
#pragma once

#include <functional>
#include <string>

#include "urbanmvs/calib/rig.h"

namespace urbanmvs::calib::internal {

// The YAML key of the sensors of one kind: "cameras", "lidars", "imus", "gnss", "frames".
const char* GroupKey(SensorKind kind);

// How a field of sensor `index` (into Rig::sensors) is named in a message; `field` may be "" (the
// sensor itself).
using FieldLabel = std::function<std::string(int index, const std::string& field)>;
// "cameras[1] (cam2).fx": the position within its kind's group, its name, the field.
std::string DefaultFieldLabel(const Rig& rig, int index, const std::string& field);

// ValidateRig with the given labels.
void ValidateRigWith(const Rig& rig, const FieldLabel& label);

}  // namespace urbanmvs::calib::internal
