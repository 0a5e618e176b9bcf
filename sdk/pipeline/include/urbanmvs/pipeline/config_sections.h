// Every top-level section of a UrbanMVS config (configs/default.yaml documents each). One file
// configures every program; a program reads the sections it needs, checks their keys, and leaves
// the others to the programs that read them: io::Config::CheckNoUnusedKeys(ConfigSections()).
// Header-only: readers of a config that link no pipeline (the fuzzers, the export command) use it
// too.
#pragma once

#include <string>
#include <vector>

namespace urbanmvs::pipeline {

inline const std::vector<std::string>& ConfigSections() {
  static const std::vector<std::string> sections = {"dataset", "patch_match", "refine",
                                                    "seeds",   "fusion",      "map",
                                                    "export",  "calib",       "seed_study"};
  return sections;
}

}  // namespace urbanmvs::pipeline
