// The YAML config: one file whose sections mirror the stages' Options structs key for key, e.g.
//
//   dataset:
//     first_frame: 10
//   mvs:
//     num_iterations: 3
//     patchmatch:            # a nested struct is a nested map
//       window_radius: 5
//
// Each Options struct exposes its fields through a free function found by argument-dependent
// lookup:
//
//   template <class V> void VisitFields(MvsOptions& o, V& v) {
//     v("num_iterations", o.num_iterations);   // bool, int, float, double, std::string, uint64_t
//     v("backend", o.backend);                 // enums with FromString(const std::string&, E*) and
//                                              // const char* ToString(E) next to them
//     v.Section("patchmatch", o.patchmatch);   // a nested struct with its own VisitFields
//   }
//
// Config::Read fills an Options struct from a section; keys missing from the file keep the struct's
// defaults. Every key read is recorded, so a typo ("num_iteration") is reported by
// CheckNoUnusedKeys() instead of silently keeping a default. ToYaml prints the effective values in
// the same layout. Errors are InputError naming the file, the key and its line: "cfg.yaml: key
// 'mvs.num_iterations' (line 3): expected an integer, found 'many'".
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

namespace urbanmvs::io {

namespace internal {
struct ConfigState;  // the parsed YAML document and the keys read so far (config.cc)
}  // namespace internal

// Visitor handed to VisitFields by Config::Read; reads one section.
class ConfigReader {
 public:
  void operator()(const char* key, bool& value);
  void operator()(const char* key, int& value);
  void operator()(const char* key, float& value);
  void operator()(const char* key, double& value);
  void operator()(const char* key, std::string& value);
  void operator()(const char* key, uint64_t& value);
  template <class E, std::enable_if_t<std::is_enum_v<E>, int> = 0>
  void operator()(const char* key, E& value) {
    std::string text;
    if (!ReadText(key, &text)) return;
    if (!FromString(text, &value)) FailEnum(key, text, ToString(value));
  }
  // A nested struct: the map under `name` (defaults kept if absent).
  template <class S>
  void Section(const char* name, S& nested) {
    ConfigReader sub = SubSection(name);
    VisitFields(nested, sub);
  }

 private:
  friend class Config;
  ConfigReader(std::shared_ptr<internal::ConfigState> state, std::string path);
  // The scalar text under `key`; false if the key is absent. Throws if it is not a scalar.
  bool ReadText(const char* key, std::string* text);
  [[noreturn]] void FailEnum(const char* key, const std::string& text, const char* current) const;
  ConfigReader SubSection(const char* name);

  std::shared_ptr<internal::ConfigState> state_;
  std::string path_;  // "mvs.patchmatch"; "" = top level
};

class Config {
 public:
  // An empty config: every Read keeps the defaults.
  Config();
  // Parses a YAML file; throws InputError(path, ...) if it cannot be read, is not valid YAML, its
  // top level is not a map, or a map repeats a key.
  static Config Load(const std::string& path);
  // The same for text in memory; `source_name` stands in for the path in messages.
  static Config FromString(const std::string& yaml_text, const std::string& source_name);

  // Reads `section` (a top-level key, or a dotted path "mvs.patchmatch"; "" = the top level) into
  // *options through VisitFields(*options, reader). A missing section or key keeps the default; a
  // value of the wrong type throws InputError naming the file, key and line.
  template <class Options>
  void Read(const std::string& section, Options* options) const {
    ConfigReader reader = Reader(section);
    VisitFields(*options, reader);
  }
  bool Has(const std::string& section) const;
  // The line of a dotted key ("patch_match.num_sources") in the file; 0 if the file does not set
  // it.
  int Line(const std::string& key) const;

  // Keys never read, as "section.key", in file order. A map under a key that was never read as a
  // section is reported once (by its own key).
  std::vector<std::string> UnusedKeys() const;
  // Throws InputError(path, "unknown key 'mvs.foo' (line 12)") (all of them, comma-separated) if
  // any. Top-level sections named in `other_sections` that were never read are not reported: one
  // file configures several commands, and each checks the sections it reads (a key of an unknown
  // section, or an unknown key of a section read, is still an error).
  void CheckNoUnusedKeys(const std::vector<std::string>& other_sections = {}) const;
  const std::string& source() const;

 private:
  explicit Config(std::shared_ptr<internal::ConfigState> state);
  ConfigReader Reader(const std::string& section) const;

  std::shared_ptr<internal::ConfigState> state_;
};

// Visitor that prints Options as YAML (used by ToYaml; sections are added in call order).
class ConfigWriter {
 public:
  template <class Options>
  void Add(const std::string& section, const Options& options) {
    Options copy = options;  // VisitFields takes a mutable struct
    const int levels = Begin(section);
    VisitFields(copy, *this);
    depth_ -= levels;
  }
  const std::string& str() const { return text_; }

  void operator()(const char* key, const bool& value);
  void operator()(const char* key, const int& value);
  void operator()(const char* key, const float& value);
  void operator()(const char* key, const double& value);
  void operator()(const char* key, const std::string& value);
  void operator()(const char* key, const uint64_t& value);
  template <class E, std::enable_if_t<std::is_enum_v<E>, int> = 0>
  void operator()(const char* key, const E& value) {
    Line(key, ToString(value));
  }
  template <class S>
  void Section(const char* name, S& nested) {
    const int levels = Begin(name);
    VisitFields(nested, *this);
    depth_ -= levels;
  }

 private:
  // Opens the maps of a (dotted) section path, "" = none; returns how many.
  int Begin(const std::string& path);
  void Line(const char* key, const std::string& value);

  std::string text_;
  int depth_ = 0;
};

// The effective values of `options` as a YAML section, e.g. for printing or saving a run's config.
template <class Options>
std::string ToYaml(const std::string& section, const Options& options) {
  ConfigWriter writer;
  writer.Add(section, options);
  return writer.str();
}

}  // namespace urbanmvs::io
