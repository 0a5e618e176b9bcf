#include "run_command.h"

#include <gtest/gtest.h>

namespace urbanmvs::testing {

int RunCommand(CommandFunction command, const std::string& name, std::vector<std::string> args,
               std::string* out) {
  args.insert(args.begin(), name);
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  ::testing::internal::CaptureStdout();
  int rc = -1;
  try {
    rc = command(static_cast<int>(argv.size()), argv.data());
  } catch (...) {
    const std::string printed = ::testing::internal::GetCapturedStdout();
    if (out != nullptr) *out = printed;
    throw;
  }
  const std::string printed = ::testing::internal::GetCapturedStdout();
  if (out != nullptr) *out = printed;
  return rc;
}

}  // namespace urbanmvs::testing
