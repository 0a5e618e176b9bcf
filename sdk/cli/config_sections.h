// The top-level sections of a UrbanMVS config (configs/default.yaml documents each). One file
// configures every command; a command reads the sections it needs, checks their keys, and leaves
// the others to the commands that read them: io::Config::CheckNoUnusedKeys(ConfigSections()).
#pragma once

#include <string>
#include <vector>

#include "args.h"
#include "urbanmvs/core/error.h"
#include "urbanmvs/io/config.h"

namespace urbanmvs::cli {

inline const std::vector<std::string>& ConfigSections() {
  static const std::vector<std::string> sections = {"dataset", "patch_match", "refine",
                                                    "seeds",   "fusion",      "map",
                                                    "export",  "calib",       "seed_study"};
  return sections;
}

// For an Options::Check() that failed with `error` ("key: problem") on `section`: an InputError
// naming the config file and the key's line where the file sets the key, else (a default or a
// command-line value) a UsageError.
[[noreturn]] inline void FailOptions(const io::Config& config, const std::string& section,
                                     const std::string& error) {
  const std::string key = section + "." + error.substr(0, error.find(':'));
  if (const int line = config.Line(key); line > 0) {
    throw InputError(config.source(),
                     "line " + std::to_string(line) + ": " + section + "." + error);
  }
  throw UsageError(section + "." + error);
}

}  // namespace urbanmvs::cli
