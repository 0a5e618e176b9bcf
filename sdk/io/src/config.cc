#include "urbanmvs/io/config.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <map>
#include <set>

#include "file_util.h"
#include "urbanmvs/core/error.h"
#include "urbanmvs/core/log.h"

namespace urbanmvs::io {

namespace internal {

struct ConfigState {
  std::string source;
  YAML::Node root;                  // a map, or null for an empty config
  std::set<std::string> used_keys;  // "mvs.num_iterations"
  std::set<std::string> sections;   // "mvs", "mvs.patchmatch": maps read through Read/Section
};

}  // namespace internal

namespace {

// Lookup through the const operator[]: yaml-cpp's non-const one may add the key to the map.
YAML::Node Child(const YAML::Node& map, const std::string& key) { return map[key]; }

std::string Join(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

std::vector<std::string> SplitPath(const std::string& path) {
  std::vector<std::string> parts;
  size_t start = 0;
  while (start <= path.size() && !path.empty()) {
    const size_t dot = path.find('.', start);
    parts.push_back(path.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return parts;
}

int LineOf(const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  return mark.line >= 0 ? mark.line + 1 : 0;
}

std::string KeyWhere(const std::string& full_key, const YAML::Node& node) {
  const int line = LineOf(node);
  return line > 0 ? StrCat("key '", full_key, "' (line ", line, ")")
                  : StrCat("key '", full_key, "'");
}

const char* KindName(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Map:
      return "a map";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Null:
      return "no value";
    default:
      return "a value";
  }
}

// Rejects repeated keys (yaml-cpp keeps both silently) and non-scalar keys, recursively.
void CheckKeys(const YAML::Node& node, const std::string& path, const std::string& source) {
  if (node.IsSequence()) {
    for (const YAML::Node& item : node) CheckKeys(item, path, source);
    return;
  }
  if (!node.IsMap()) return;
  std::map<std::string, int> seen;
  for (const auto& entry : node) {
    if (!entry.first.IsScalar()) {
      throw InputError(source, StrCat("line ", LineOf(entry.first), ": keys must be plain names"));
    }
    const std::string key = entry.first.Scalar();
    const std::string full = Join(path, key);
    const int line = LineOf(entry.first);
    if (!seen.emplace(key, line).second) {
      throw InputError(
          source, StrCat("key '", full, "' appears twice (lines ", seen[key], " and ", line, ")"));
    }
    CheckKeys(entry.second, full, source);
  }
}

// The map at a dotted path, or a null node if some part is absent. Throws if a part is not a map.
YAML::Node Resolve(const internal::ConfigState& state, const std::string& path) {
  YAML::Node node;
  node.reset(state.root);
  std::string walked;
  for (const std::string& part : SplitPath(path)) {
    if (!node.IsMap()) return YAML::Node();
    YAML::Node child = Child(node, part);
    walked = Join(walked, part);
    if (!child.IsDefined() || child.IsNull()) return YAML::Node();
    if (!child.IsMap()) {
      throw InputError(state.source, StrCat("section '", walked, "' (line ", LineOf(child),
                                            "): expected a map of keys, found ", KindName(child)));
    }
    node.reset(child);  // rebinds; `node = child` would overwrite the parent's content (yaml-cpp)
  }
  return node;
}

void CollectUnused(const internal::ConfigState& state, const YAML::Node& node,
                   const std::string& path, std::vector<std::pair<std::string, int>>* out) {
  if (!node.IsMap()) return;
  for (const auto& entry : node) {
    const std::string full = Join(path, entry.first.Scalar());
    if (state.used_keys.count(full)) continue;
    if (state.sections.count(full) && entry.second.IsMap()) {
      CollectUnused(state, entry.second, full, out);
      continue;
    }
    if (state.sections.count(full) && entry.second.IsNull())
      continue;  // "mvs:" with nothing under it
    out->emplace_back(full, LineOf(entry.first));
  }
}

std::string FormatDouble(double v, int short_digits, int exact_digits, bool is_float) {
  if (std::isinf(v)) return v > 0 ? ".inf" : "-.inf";
  char buffer[40];
  std::snprintf(buffer, sizeof(buffer), "%.*g", short_digits, v);
  const double back = std::strtod(buffer, nullptr);
  const bool exact = is_float ? static_cast<float>(back) == static_cast<float>(v) : back == v;
  if (!exact) std::snprintf(buffer, sizeof(buffer), "%.*g", exact_digits, v);
  std::string s = buffer;
  // Keep floats recognisable as floats ("1.0", not "1").
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

std::string Quote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else {
      out += c;
    }
  }
  return out + "\"";
}

}  // namespace

// ----------------------------------------------------------------------------------------------
// ConfigReader
// ----------------------------------------------------------------------------------------------

ConfigReader::ConfigReader(std::shared_ptr<internal::ConfigState> state, std::string path)
    : state_(std::move(state)), path_(std::move(path)) {}

bool ConfigReader::ReadText(const char* key, std::string* text) {
  const YAML::Node section = Resolve(*state_, path_);
  if (!section.IsMap()) return false;
  const YAML::Node node = Child(section, key);
  if (!node.IsDefined()) return false;
  const std::string full = Join(path_, key);
  state_->used_keys.insert(full);
  if (node.IsNull()) {
    *text = "";
    return true;
  }
  if (!node.IsScalar()) {
    throw InputError(state_->source, StrCat(KeyWhere(full, node),
                                            ": expected a single value, found ", KindName(node)));
  }
  *text = node.Scalar();
  return true;
}

void ConfigReader::FailEnum(const char* key, const std::string& text, const char* current) const {
  const YAML::Node node = Child(Resolve(*state_, path_), key);
  throw InputError(state_->source,
                   StrCat(KeyWhere(Join(path_, key), node), ": '", text,
                          "' is not a valid value (the default is '", current, "')"));
}

ConfigReader ConfigReader::SubSection(const char* name) {
  const std::string full = Join(path_, name);
  state_->sections.insert(full);
  Resolve(*state_, full);  // throws if it is there but not a map
  return ConfigReader(state_, full);
}

namespace {

[[noreturn]] void TypeError(const internal::ConfigState& state, const std::string& path,
                            const char* key, const char* expected, const std::string& text) {
  const YAML::Node node = Child(Resolve(state, path), key);
  throw InputError(state.source, StrCat(KeyWhere(Join(path, key), node), ": expected ", expected,
                                        ", found '", text, "'"));
}

}  // namespace

void ConfigReader::operator()(const char* key, bool& value) {
  std::string t;
  if (!ReadText(key, &t)) return;
  static const char* kTrue[] = {"true", "True", "TRUE", "yes", "Yes", "YES", "on", "On", "ON"};
  static const char* kFalse[] = {"false", "False", "FALSE", "no", "No", "NO", "off", "Off", "OFF"};
  for (const char* s : kTrue) {
    if (t == s) {
      value = true;
      return;
    }
  }
  for (const char* s : kFalse) {
    if (t == s) {
      value = false;
      return;
    }
  }
  TypeError(*state_, path_, key, "true or false", t);
}

void ConfigReader::operator()(const char* key, int& value) {
  std::string t;
  if (!ReadText(key, &t)) return;
  int64_t v = 0;
  if (!internal::ParseInt64(t, &v) || v < std::numeric_limits<int>::min() ||
      v > std::numeric_limits<int>::max()) {
    TypeError(*state_, path_, key, "an integer", t);
  }
  value = static_cast<int>(v);
}

void ConfigReader::operator()(const char* key, uint64_t& value) {
  std::string t;
  if (!ReadText(key, &t)) return;
  if (!internal::ParseUint64(t, &value)) TypeError(*state_, path_, key, "an integer >= 0", t);
}

void ConfigReader::operator()(const char* key, double& value) {
  std::string t;
  if (!ReadText(key, &t)) return;
  if (t == ".inf" || t == "inf" || t == "+.inf") {
    value = std::numeric_limits<double>::infinity();
  } else if (t == "-.inf" || t == "-inf") {
    value = -std::numeric_limits<double>::infinity();
  } else if (!internal::ParseDouble(t, &value)) {
    TypeError(*state_, path_, key, "a number", t);
  }
}

void ConfigReader::operator()(const char* key, float& value) {
  double v = value;
  (*this)(key, v);
  if (std::isfinite(v) && std::abs(v) > FLT_MAX) {
    std::string t;
    ReadText(key, &t);
    TypeError(*state_, path_, key, "a number in float range", t);
  }
  value = static_cast<float>(v);
}

void ConfigReader::operator()(const char* key, std::string& value) {
  std::string t;
  if (ReadText(key, &t)) value = t;
}

// ----------------------------------------------------------------------------------------------
// Config
// ----------------------------------------------------------------------------------------------

Config::Config() : state_(std::make_shared<internal::ConfigState>()) {}

Config::Config(std::shared_ptr<internal::ConfigState> state) : state_(std::move(state)) {}

Config Config::FromString(const std::string& yaml_text, const std::string& source_name) {
  auto state = std::make_shared<internal::ConfigState>();
  state->source = source_name;
  try {
    state->root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw InputError(source_name, StrCat("line ", e.mark.line + 1, ": YAML syntax error: ", e.msg));
  }
  if (!state->root.IsNull() && !state->root.IsMap()) {
    throw InputError(source_name, "expected a map of sections at the top level, found " +
                                      std::string(KindName(state->root)));
  }
  CheckKeys(state->root, "", source_name);
  return Config(state);
}

Config Config::Load(const std::string& path) {
  constexpr size_t kMaxConfigBytes = 16u << 20;  // far beyond any config; /dev/zero stops here
  return FromString(internal::ReadFileBytes(path, kMaxConfigBytes), path);
}

ConfigReader Config::Reader(const std::string& section) const {
  std::string walked;
  for (const std::string& part : SplitPath(section)) {
    walked = Join(walked, part);
    state_->sections.insert(walked);
  }
  Resolve(*state_, section);  // throws if it is there but not a map
  return ConfigReader(state_, section);
}

bool Config::Has(const std::string& section) const { return Resolve(*state_, section).IsMap(); }

int Config::Line(const std::string& key) const {
  const size_t dot = key.rfind('.');
  const YAML::Node section = Resolve(*state_, dot == std::string::npos ? "" : key.substr(0, dot));
  if (!section.IsMap()) return 0;
  const YAML::Node value = Child(section, key.substr(dot == std::string::npos ? 0 : dot + 1));
  return value.IsDefined() ? LineOf(value) : 0;
}

std::vector<std::string> Config::UnusedKeys() const {
  std::vector<std::pair<std::string, int>> unused;
  CollectUnused(*state_, state_->root, "", &unused);
  std::vector<std::string> keys;
  for (const auto& [key, line] : unused) keys.push_back(key);
  return keys;
}

void Config::CheckNoUnusedKeys(const std::vector<std::string>& other_sections) const {
  std::vector<std::pair<std::string, int>> unused;
  CollectUnused(*state_, state_->root, "", &unused);
  unused.erase(std::remove_if(unused.begin(), unused.end(),
                              [&](const std::pair<std::string, int>& u) {
                                return std::find(other_sections.begin(), other_sections.end(),
                                                 u.first) != other_sections.end();
                              }),
               unused.end());
  if (unused.empty()) return;
  std::string problem = unused.size() == 1 ? "unknown key " : "unknown keys ";
  for (size_t i = 0; i < unused.size(); ++i) {
    if (i > 0) problem += ", ";
    problem += StrCat("'", unused[i].first, "' (line ", unused[i].second, ")");
  }
  throw InputError(state_->source, problem);
}

const std::string& Config::source() const { return state_->source; }

// ----------------------------------------------------------------------------------------------
// ConfigWriter
// ----------------------------------------------------------------------------------------------

int ConfigWriter::Begin(const std::string& path) {
  const std::vector<std::string> parts = SplitPath(path);
  for (const std::string& part : parts) {
    text_ += std::string(2 * depth_, ' ') + part + ":\n";
    ++depth_;
  }
  return static_cast<int>(parts.size());
}

void ConfigWriter::Line(const char* key, const std::string& value) {
  text_ += std::string(2 * depth_, ' ') + key + ": " + value + "\n";
}

void ConfigWriter::operator()(const char* key, const bool& value) {
  Line(key, value ? "true" : "false");
}
void ConfigWriter::operator()(const char* key, const int& value) {
  Line(key, std::to_string(value));
}
void ConfigWriter::operator()(const char* key, const uint64_t& value) {
  Line(key, std::to_string(value));
}
void ConfigWriter::operator()(const char* key, const float& value) {
  Line(key, FormatDouble(value, 7, 9, true));
}
void ConfigWriter::operator()(const char* key, const double& value) {
  Line(key, FormatDouble(value, 15, 17, false));
}
void ConfigWriter::operator()(const char* key, const std::string& value) {
  Line(key, Quote(value));
}

}  // namespace urbanmvs::io
