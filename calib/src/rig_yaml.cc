// The rig's YAML: parsed with yaml-cpp, every key checked (type, count, unknown keys) with its
// line, and written by hand so that the layout stays the one documented in rig.h.
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <map>
#include <set>

#include <yaml-cpp/yaml.h>

#include "kitti_text.h"
#include "rig_check.h"
#include "urbanmvs/calib/rig.h"
#include "urbanmvs/core/error.h"
#include "urbanmvs/core/log.h"

namespace urbanmvs::calib {

namespace {

constexpr SensorKind kGroupOrder[] = {SensorKind::kCamera, SensorKind::kLidar, SensorKind::kImu,
                                      SensorKind::kGnss, SensorKind::kFrame};

int Line(const YAML::Node& node) { return node.Mark().line + 1; }

// Reads one sensor's map, recording the line of every key for the messages of the checks.
class SensorParser {
 public:
  SensorParser(const std::string& source, std::string label) : source_(source), label_(label) {}

  [[noreturn]] void Fail(const std::string& key, const YAML::Node& node,
                         const std::string& problem) const {
    throw InputError(source_, StrCat(label_, key.empty() ? "" : "." + key, " (line ", Line(node),
                                     "): ", problem));
  }

  std::string Scalar(const std::string& key, const YAML::Node& node) const {
    if (!node.IsScalar()) Fail(key, node, "expected a single value");
    return node.Scalar();
  }
  double Number(const std::string& key, const YAML::Node& node) const {
    const std::string text = Scalar(key, node);
    errno = 0;
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(v)) {
      Fail(key, node, "expected a finite number, found '" + text + "'");
    }
    return v;
  }
  int Integer(const std::string& key, const YAML::Node& node) const {
    const std::string text = Scalar(key, node);
    errno = 0;
    char* end = nullptr;
    const long v = std::strtol(text.c_str(), &end, 10);
    if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE || v < INT32_MIN ||
        v > INT32_MAX) {
      Fail(key, node, "expected an integer, found '" + text + "'");
    }
    return static_cast<int>(v);
  }
  Pose Pose3x4(const std::string& key, const YAML::Node& node) const {
    if (!node.IsSequence() || node.size() != 12) {
      Fail(key, node,
           StrCat("expected a list of 12 numbers (row-major [R | t]), found ",
                  node.IsSequence() ? std::to_string(node.size()) + " values" : "no list"));
    }
    Pose pose = Pose::Identity();
    for (int i = 0; i < 12; ++i) {
      pose.matrix()(i / 4, i % 4) = Number(StrCat(key, "[", i, "]"), node[i]);
    }
    return pose;
  }

  const std::string& label() const { return label_; }

 private:
  const std::string& source_;
  std::string label_;
};

RigSensor ParseSensor(const YAML::Node& node, SensorKind kind, const SensorParser& p,
                      std::map<std::string, int>* lines) {
  if (!node.IsMap()) p.Fail("", node, "expected a map of keys (name, T_parent_sensor, ...)");
  std::set<std::string> allowed = {"name", "parent", "T_parent_sensor", "time_offset"};
  if (kind == SensorKind::kCamera) allowed.insert({"width", "height", "fx", "fy", "cx", "cy"});
  RigSensor s;
  s.kind = kind;
  std::set<std::string> seen;
  for (const auto& item : node) {
    const std::string key = item.first.Scalar();
    const YAML::Node& value = item.second;
    if (allowed.count(key) == 0) {
      std::string keys;
      for (const std::string& k : allowed) keys += (keys.empty() ? "" : ", ") + k;
      p.Fail(key, item.first,
             "unknown key (a " + std::string(ToString(kind)) + " has " + keys + ")");
    }
    if (!seen.insert(key).second) p.Fail(key, item.first, "appears twice");
    (*lines)[key] = Line(value);
    if (key == "name") {
      s.name = p.Scalar(key, value);
    } else if (key == "parent") {
      s.parent = p.Scalar(key, value);
    } else if (key == "T_parent_sensor") {
      s.T_parent_sensor = p.Pose3x4(key, value);
    } else if (key == "time_offset") {
      s.time_offset = p.Number(key, value);
    } else if (key == "width") {
      s.camera.width = p.Integer(key, value);
    } else if (key == "height") {
      s.camera.height = p.Integer(key, value);
    } else if (key == "fx") {
      s.camera.fx = p.Number(key, value);
    } else if (key == "fy") {
      s.camera.fy = p.Number(key, value);
    } else if (key == "cx") {
      s.camera.cx = p.Number(key, value);
    } else if (key == "cy") {
      s.camera.cy = p.Number(key, value);
    }
  }
  std::vector<std::string> required = {"name", "T_parent_sensor"};
  if (kind == SensorKind::kCamera) {
    required.insert(required.end(), {"width", "height", "fx", "fy", "cx", "cy"});
  }
  for (const std::string& key : required) {
    if (seen.count(key) == 0) p.Fail(key, node, "missing");
  }
  (*lines)[""] = Line(node);
  return s;
}

// Shortest text that reads back as the same double ("0.1", "707.0912", "1e-05").
std::string FormatDouble(double value) {
  if (value == 0) return "0";  // also -0
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, result.ptr);
}

}  // namespace

Rig RigFromYaml(const std::string& yaml_text, const std::string& source_name) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw InputError(source_name, StrCat("line ", e.mark.line + 1, ": not valid YAML: ", e.msg));
  }
  Rig rig;
  rig.source = source_name;
  if (root.IsNull()) throw InputError(source_name, "empty: a rig needs at least one sensor");
  if (!root.IsMap()) {
    throw InputError(
        source_name,
        StrCat("line ", Line(root), ": expected a map with cameras, lidars, imus, gnss, frames"));
  }
  std::map<std::string, YAML::Node> groups;
  for (const auto& item : root) {
    const std::string key = item.first.Scalar();
    bool known = false;
    for (SensorKind k : kGroupOrder) known = known || key == internal::GroupKey(k);
    if (!known) {
      throw InputError(source_name,
                       StrCat(key, " (line ", Line(item.first),
                              "): unknown key (a rig has cameras, lidars, imus, gnss, frames)"));
    }
    if (groups.count(key)) {
      throw InputError(source_name, StrCat(key, " (line ", Line(item.first), "): appears twice"));
    }
    groups[key] = item.second;
  }
  std::vector<std::map<std::string, int>> lines;
  for (SensorKind kind : kGroupOrder) {
    const auto it = groups.find(internal::GroupKey(kind));
    if (it == groups.end() || it->second.IsNull()) continue;
    const YAML::Node& list = it->second;
    if (!list.IsSequence()) {
      throw InputError(source_name, StrCat(it->first, " (line ", Line(list),
                                           "): expected a list of ", ToString(kind), "s"));
    }
    for (size_t i = 0; i < list.size(); ++i) {
      std::string label = StrCat(it->first, "[", i, "]");
      if (list[i].IsMap() && list[i]["name"] && list[i]["name"].IsScalar()) {
        label += " (" + list[i]["name"].Scalar() + ")";
      }
      lines.emplace_back();
      rig.sensors.push_back(
          ParseSensor(list[i], kind, SensorParser(source_name, label), &lines.back()));
    }
  }
  if (rig.sensors.empty()) throw InputError(source_name, "no sensors: a rig needs at least one");
  internal::ValidateRigWith(rig, [&rig, &lines](int i, const std::string& field) {
    const auto it = lines[i].find(field);
    const int line = it != lines[i].end() ? it->second : lines[i].at("");
    return StrCat(internal::DefaultFieldLabel(rig, i, field), " (line ", line, ")");
  });
  return rig;
}

Rig ReadRig(const std::string& path) { return RigFromYaml(internal::ReadTextFile(path), path); }

std::string RigToYaml(const Rig& rig) {
  std::string text = "# UrbanMVS sensor rig (urbanmvs/calib/rig.h describes the keys)\n";
  for (SensorKind kind : kGroupOrder) {
    const std::string key = internal::GroupKey(kind);
    bool any = false;
    for (const RigSensor& s : rig.sensors) {
      if (s.kind != kind) continue;
      if (!any) text += key + ":\n";
      any = true;
      text += "  - name: " + s.name + "\n";
      if (kind == SensorKind::kCamera) {
        const PinholeCamera& c = s.camera;
        text += StrCat("    width: ", c.width, "\n    height: ", c.height, "\n");
        text += "    fx: " + FormatDouble(c.fx) + "\n    fy: " + FormatDouble(c.fy) + "\n";
        text += "    cx: " + FormatDouble(c.cx) + "\n    cy: " + FormatDouble(c.cy) + "\n";
      }
      text += "    parent: " + s.parent + "\n";
      text += "    T_parent_sensor: [";
      for (int r = 0; r < 3; ++r) {
        if (r > 0) text += ",\n                      ";
        for (int c = 0; c < 4; ++c) {
          text += (c > 0 ? ", " : "") + FormatDouble(s.T_parent_sensor.matrix()(r, c));
        }
      }
      text += "]\n";
      text += "    time_offset: " + FormatDouble(s.time_offset) + "\n";
    }
    if (!any) text += key + ": []\n";
  }
  return text;
}

void WriteRig(const std::string& path, const Rig& rig) {
  if (rig.source.empty()) {
    Rig named = rig;  // a rig built in memory: its problems are those of the file being written
    named.source = path;
    ValidateRig(named);
  } else {
    ValidateRig(rig);
  }
  internal::WriteTextFileAtomically(path, RigToYaml(rig));
}

}  // namespace urbanmvs::calib
