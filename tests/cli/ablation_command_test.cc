// `urbanmvs ablation`: the outputs are checked before the work (they were opened only after all of
// it), and a file that was not there is not left behind by the check.
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "args.h"
#include "run_command.h"
#include "test_data.h"
#include "urbanmvs/core/error.h"

namespace urbanmvs::cli {
int RunAblation(int argc, char** argv);
}

namespace urbanmvs::cli {
namespace {

namespace fs = std::filesystem;

template <class E>
std::string ErrorOf(std::vector<std::string> args) {
  return ::urbanmvs::testing::CommandError<E>(RunAblation, "ablation", std::move(args));
}

TEST(AblationCommand, UnwritableOutputsFailBeforeTheWork) {
  const std::string dir = ::urbanmvs::testing::TempDir("ablation_cmd");
  // The dataset does not exist either: the output is what the error names, so it came first.
  const std::string missing = dir + "/no_dataset";
  const std::string out = dir + "/no_folder/results.md";
  const std::string e = ErrorOf<InputError>({missing, "--out", out});
  EXPECT_NE(e.find(out + ": cannot write"), std::string::npos) << e;

  const std::string good = dir + "/results.md";
  const std::string json = dir + "/no_folder/results.json";
  const std::string j = ErrorOf<InputError>({missing, "--out", good, "--json", json});
  EXPECT_NE(j.find(json + ": cannot write"), std::string::npos) << j;
  EXPECT_FALSE(fs::exists(good)) << "the check left an empty " << good;

  // Writable outputs: the dataset is the next error.
  const std::string d = ErrorOf<InputError>({missing, "--out", good});
  EXPECT_NE(d.find(missing), std::string::npos) << d;
  EXPECT_FALSE(fs::exists(good));
}

}  // namespace
}  // namespace urbanmvs::cli
