// The config's sections (pipeline::ConfigSections) and the errors of options read from a config.
#pragma once

#include <string>
#include <vector>

#include "args.h"
#include "urbanmvs/core/error.h"
#include "urbanmvs/io/config.h"
#include "urbanmvs/pipeline/config_sections.h"

namespace urbanmvs::cli {

using pipeline::ConfigSections;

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
