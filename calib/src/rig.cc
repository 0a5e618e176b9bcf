#include "urbanmvs/calib/rig.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "rig_check.h"
#include "urbanmvs/core/error.h"
#include "urbanmvs/core/log.h"

namespace urbanmvs::calib {

namespace {

constexpr SensorKind kKinds[] = {SensorKind::kCamera, SensorKind::kLidar, SensorKind::kImu,
                                 SensorKind::kGnss, SensorKind::kFrame};

bool ValidNameCharacter(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
         c == '-' || c == '.';
}

// The problem of one sensor taken alone ("" if none); *field names the field.
std::string SensorProblem(const RigSensor& s, std::string* field) {
  if (s.name.empty()) {
    *field = "name";
    return "empty";
  }
  for (char c : s.name) {
    if (!ValidNameCharacter(c)) {
      *field = "name";
      return StrCat("'", s.name, "' has a character other than letters, digits, '_', '-', '.'");
    }
  }
  if (s.name == kRigFrame) {
    *field = "name";
    return StrCat("'", kRigFrame, "' is the rig's own frame");
  }
  if (s.parent.empty()) {
    *field = "parent";
    return StrCat("empty (use '", kRigFrame, "' for the rig frame)");
  }
  if (s.parent == s.name) {
    *field = "parent";
    return "a sensor cannot be its own parent";
  }
  *field = "T_parent_sensor";
  const Eigen::Matrix4d& m = s.T_parent_sensor.matrix();
  if (!m.allFinite()) return "not finite";
  if (m.row(3) != Eigen::RowVector4d(0, 0, 0, 1)) return "last row is not (0, 0, 0, 1)";
  const Eigen::Matrix3d r = s.T_parent_sensor.linear();
  const double error = (r * r.transpose() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (!(error <= kRotationTolerance)) {
    return StrCat("rotation is not orthonormal (|R R^T - I| = ", error, ", tolerance ",
                  kRotationTolerance, ")");
  }
  if (!(r.determinant() > 0)) {
    return StrCat("rotation is a reflection (det = ", r.determinant(), ")");
  }
  if (!std::isfinite(s.time_offset)) {
    *field = "time_offset";
    return "not finite";
  }
  if (s.kind == SensorKind::kCamera) {
    const PinholeCamera& c = s.camera;
    if (c.width <= 0 || c.height <= 0) {
      *field = c.width <= 0 ? "width" : "height";
      return StrCat("image size must be positive (is ", c.width, " x ", c.height, ")");
    }
    const std::pair<const char*, double> focal[] = {{"fx", c.fx}, {"fy", c.fy}};
    for (const auto& [name, value] : focal) {
      if (!(std::isfinite(value) && value > 0)) {
        *field = name;
        return StrCat("focal length must be finite and positive (is ", value, ")");
      }
    }
    const std::pair<const char*, double> centre[] = {{"cx", c.cx}, {"cy", c.cy}};
    for (const auto& [name, value] : centre) {
      if (!std::isfinite(value)) {
        *field = name;
        return "not finite";
      }
    }
  }
  field->clear();
  return "";
}

}  // namespace

const char* ToString(SensorKind kind) {
  switch (kind) {
    case SensorKind::kCamera:
      return "camera";
    case SensorKind::kLidar:
      return "lidar";
    case SensorKind::kImu:
      return "imu";
    case SensorKind::kGnss:
      return "gnss";
    case SensorKind::kFrame:
      return "frame";
  }
  return "unknown";
}

bool FromString(const std::string& text, SensorKind* kind) {
  for (SensorKind k : kKinds) {
    if (text == ToString(k)) {
      *kind = k;
      return true;
    }
  }
  return false;
}

namespace internal {

const char* GroupKey(SensorKind kind) {
  switch (kind) {
    case SensorKind::kCamera:
      return "cameras";
    case SensorKind::kLidar:
      return "lidars";
    case SensorKind::kImu:
      return "imus";
    case SensorKind::kGnss:
      return "gnss";
    case SensorKind::kFrame:
      return "frames";
  }
  return "unknown";
}

std::string DefaultFieldLabel(const Rig& rig, int index, const std::string& field) {
  const RigSensor& s = rig.sensors[index];
  int position = 0;
  for (int i = 0; i < index; ++i) position += rig.sensors[i].kind == s.kind;
  std::string label = StrCat(GroupKey(s.kind), "[", position, "]");
  if (!s.name.empty()) label += " (" + s.name + ")";
  if (!field.empty()) label += "." + field;
  return label;
}

void ValidateRigWith(const Rig& rig, const FieldLabel& label) {
  const int n = static_cast<int>(rig.sensors.size());
  std::set<std::string> names;
  for (int i = 0; i < n; ++i) {
    std::string field;
    const std::string problem = SensorProblem(rig.sensors[i], &field);
    if (!problem.empty()) throw InputError(rig.source, label(i, field) + ": " + problem);
    if (!names.insert(rig.sensors[i].name).second) {
      throw InputError(rig.source, label(i, "name") + ": '" + rig.sensors[i].name +
                                       "' is used by another sensor too");
    }
  }
  for (int i = 0; i < n; ++i) {
    const std::string& parent = rig.sensors[i].parent;
    if (parent != kRigFrame && names.count(parent) == 0) {
      throw InputError(rig.source, label(i, "parent") + ": no sensor or frame called '" + parent +
                                       "' in the rig");
    }
  }
  // A chain longer than the number of sensors has to visit one twice.
  for (int i = 0; i < n; ++i) {
    std::string at = rig.sensors[i].parent;
    for (int steps = 0; at != kRigFrame; ++steps) {
      if (steps > n) {
        throw InputError(rig.source, label(i, "parent") +
                                         ": the chain of parents loops and never reaches '" +
                                         kRigFrame + "'");
      }
      at = rig.Find(at)->parent;
    }
  }
}

}  // namespace internal

const RigSensor* Rig::Find(const std::string& name) const {
  for (const RigSensor& s : sensors) {
    if (s.name == name) return &s;
  }
  return nullptr;
}

RigSensor* Rig::Find(const std::string& name) {
  for (RigSensor& s : sensors) {
    if (s.name == name) return &s;
  }
  return nullptr;
}

std::vector<std::string> Rig::Names(SensorKind kind) const {
  std::vector<std::string> names;
  for (const RigSensor& s : sensors) {
    if (s.kind == kind) names.push_back(s.name);
  }
  return names;
}

const RigSensor& Rig::Require(const std::string& name, SensorKind kind) const {
  const RigSensor* s = Find(name);
  if (s != nullptr && s->kind == kind) return *s;
  std::string present;
  for (const std::string& other : Names(kind)) present += (present.empty() ? "" : ", ") + other;
  if (present.empty()) present = "none";
  std::string problem = StrCat("missing ", ToString(kind), " '", name, "' (",
                               internal::GroupKey(kind), ": ", present, ")");
  if (s != nullptr) problem += StrCat("; '", name, "' is a ", ToString(s->kind));
  throw InputError(source, problem);
}

Pose Rig::RigFromSensor(const std::string& name) const {
  Pose T = Pose::Identity();
  std::string at = name;
  for (size_t steps = 0; at != kRigFrame; ++steps) {
    const RigSensor* s = Find(at);
    if (s == nullptr) {
      throw InputError(source, StrCat("no sensor or frame called '", at, "' in the rig"));
    }
    if (steps > sensors.size()) {
      throw InputError(source, StrCat("the chain of parents of '", name, "' loops"));
    }
    T = s->T_parent_sensor * T;
    at = s->parent;
  }
  return T;
}

Pose Rig::Transform(const std::string& to, const std::string& from) const {
  // Through the nearest common ancestor, so that a sensor relative to its own parent is exactly its
  // T_parent_sensor (the converters write back the numbers they read).
  std::vector<std::string> above_to = {to};
  for (std::string at = to; at != kRigFrame;) {
    const RigSensor* s = Find(at);
    if (s == nullptr) {
      throw InputError(source, StrCat("no sensor or frame called '", at, "' in the rig"));
    }
    if (above_to.size() > sensors.size() + 1) {
      throw InputError(source, StrCat("the chain of parents of '", to, "' loops"));
    }
    at = s->parent;
    above_to.push_back(at);
  }
  Pose T_ancestor_from = Pose::Identity();
  std::string ancestor = from;
  for (size_t steps = 0; std::find(above_to.begin(), above_to.end(), ancestor) == above_to.end();
       ++steps) {
    const RigSensor* s = Find(ancestor);
    if (s == nullptr) {
      throw InputError(source, StrCat("no sensor or frame called '", ancestor, "' in the rig"));
    }
    if (steps > sensors.size()) {
      throw InputError(source, StrCat("the chain of parents of '", from, "' loops"));
    }
    T_ancestor_from = s->T_parent_sensor * T_ancestor_from;
    ancestor = s->parent;
  }
  Pose T_ancestor_to = Pose::Identity();
  for (std::string at = to; at != ancestor;) {
    const RigSensor* s = Find(at);
    T_ancestor_to = s->T_parent_sensor * T_ancestor_to;
    at = s->parent;
  }
  if (ancestor == to) return T_ancestor_from;
  return T_ancestor_to.inverse() * T_ancestor_from;
}

void Rig::SetTransform(const std::string& to, const std::string& name, const Pose& T_to_sensor) {
  RigSensor* s = Find(name);
  if (s == nullptr) {
    throw InputError(source, StrCat("no sensor or frame called '", name, "' in the rig"));
  }
  // Transform(parent, to) must not depend on the pose being set.
  for (std::string at = to; at != kRigFrame;) {
    if (at == name) {
      throw InputError(source, StrCat("cannot place '", name, "' relative to '", to,
                                      "', whose pose depends on it"));
    }
    const RigSensor* a = Find(at);
    if (a == nullptr) {
      throw InputError(source, StrCat("no sensor or frame called '", at, "' in the rig"));
    }
    at = a->parent;
  }
  s->T_parent_sensor = Transform(s->parent, to) * T_to_sensor;
}

void ValidateRig(const Rig& rig) {
  internal::ValidateRigWith(
      rig, [&rig](int i, const std::string& f) { return internal::DefaultFieldLabel(rig, i, f); });
}

}  // namespace urbanmvs::calib
