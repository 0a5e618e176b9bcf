// Runs a CLI command function (`int Run<Name>(int argc, char** argv)` of sdk/cli) in the test
// process with `args` as its arguments after the command name, capturing what it prints on stdout.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace urbanmvs::testing {

using CommandFunction = int (*)(int argc, char** argv);

// The command's exit code; its stdout goes to *out (if given), also when it throws (the exception
// is rethrown).
int RunCommand(CommandFunction command, const std::string& name, std::vector<std::string> args,
               std::string* out = nullptr);

// The what() of the exception of type E the command throws; "" if it throws none of that type.
template <class E>
std::string CommandError(CommandFunction command, const std::string& name,
                         std::vector<std::string> args) {
  try {
    RunCommand(command, name, std::move(args));
  } catch (const E& e) {
    return e.what();
  }
  return "";
}

}  // namespace urbanmvs::testing
