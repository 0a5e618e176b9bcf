// The CLI's command table: each subcommand is a Run function taking its own arguments (argv[0] is
// the subcommand's name). Commands parse flags, load a config into Options, Check() them and call
// the library; they hold no algorithms.
#pragma once

#include <string>
#include <vector>

namespace urbanmvs::cli {

struct Command {
  const char* name;
  const char* summary;  // one line for `urbanmvs --help`
  int (*run)(int argc, char** argv);
};

// Every registered command, in the order `urbanmvs --help` lists them.
const std::vector<Command>& Commands();

}  // namespace urbanmvs::cli
