// The top-level sections of a UrbanMVS config (configs/default.yaml documents each). One file
// configures every command; a command reads the sections it needs, checks their keys, and leaves
// the others to the commands that read them: io::Config::CheckNoUnusedKeys(ConfigSections()).
#pragma once

#include <string>
#include <vector>

namespace urbanmvs::cli {

inline const std::vector<std::string>& ConfigSections() {
  static const std::vector<std::string> sections = {"dataset", "patch_match", "refine",
                                                    "seeds",   "fusion",      "map",
                                                    "export",  "calib",       "seed_study"};
  return sections;
}

}  // namespace urbanmvs::cli
