// Runs a CLI command function (`int Run<Name>(int argc, char** argv)` of sdk/cli) in the test
// process with `args` as its arguments after the command name, capturing what it prints on stdout.
#pragma once

#include <string>
#include <vector>

namespace urbanmvs::testing {

using CommandFunction = int (*)(int argc, char** argv);

// The command's exit code; its stdout goes to *out (if given), also when it throws (the exception
// is rethrown).
int RunCommand(CommandFunction command, const std::string& name, std::vector<std::string> args,
               std::string* out = nullptr);

}  // namespace urbanmvs::testing
