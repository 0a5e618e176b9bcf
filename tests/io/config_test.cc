#include "urbanmvs/io/config.h"

#include <cmath>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "io_test_util.h"
#include "test_data.h"
#include "urbanmvs/io/dataset.h"

namespace urbanmvs::io {
namespace test_stage {

// A stand-in for a stage's options, with every supported field type, an enum and a nested struct.
enum class Backend { kCpu, kCuda };
const char* ToString(Backend b) { return b == Backend::kCpu ? "cpu" : "cuda"; }
bool FromString(const std::string& s, Backend* b) {
  if (s == "cpu")
    *b = Backend::kCpu;
  else if (s == "cuda")
    *b = Backend::kCuda;
  else
    return false;
  return true;
}

struct WindowOptions {
  int radius = 5;
  float sigma = 0.2f;
};

struct StageOptions {
  int num_iterations = 3;
  double min_depth = 0.5;
  float max_depth = 80.0f;
  bool geometric = true;
  std::string name = "default";
  uint64_t seed = 42;
  Backend backend = Backend::kCpu;
  WindowOptions window;
};

template <class V>
void VisitFields(WindowOptions& o, V& v) {
  v("radius", o.radius);
  v("sigma", o.sigma);
}

template <class V>
void VisitFields(StageOptions& o, V& v) {
  v("num_iterations", o.num_iterations);
  v("min_depth", o.min_depth);
  v("max_depth", o.max_depth);
  v("geometric", o.geometric);
  v("name", o.name);
  v("seed", o.seed);
  v("backend", o.backend);
  v.Section("window", o.window);
}

}  // namespace test_stage

namespace {

using test_stage::Backend;
using test_stage::StageOptions;

TEST(Config, ReadsValuesKeepsDefaultsAndParsesEnums) {
  const Config config = Config::FromString(
      "# a comment\n"
      "mvs:\n"
      "  num_iterations: 7\n"
      "  geometric: no\n"
      "  name: 'street run'\n"
      "  seed: 18446744073709551615\n"
      "  backend: cuda\n"
      "  window:\n"
      "    sigma: 0.35\n"
      "dataset:\n"
      "  first_frame: 10\n"
      "  format: kitti_raw\n",
      "test.yaml");
  StageOptions o;
  config.Read("mvs", &o);
  EXPECT_EQ(o.num_iterations, 7);
  EXPECT_FALSE(o.geometric);
  EXPECT_EQ(o.name, "street run");
  EXPECT_EQ(o.seed, 18446744073709551615ull);
  EXPECT_EQ(o.backend, Backend::kCuda);
  EXPECT_FLOAT_EQ(o.window.sigma, 0.35f);
  // Keys absent from the file keep their defaults.
  EXPECT_EQ(o.min_depth, 0.5);
  EXPECT_EQ(o.max_depth, 80.0f);
  EXPECT_EQ(o.window.radius, 5);
  DatasetOptions d;
  config.Read("dataset", &d);
  EXPECT_EQ(d.first_frame, 10);
  EXPECT_EQ(d.format, DatasetFormat::kKittiRaw);
  EXPECT_EQ(d.step, 1);
  EXPECT_TRUE(config.Has("mvs"));
  EXPECT_TRUE(config.Has("mvs.window"));
  EXPECT_FALSE(config.Has("fusion"));
  // A missing section keeps everything.
  StageOptions untouched;
  config.Read("fusion", &untouched);
  EXPECT_EQ(untouched.num_iterations, 3);
  EXPECT_TRUE(config.UnusedKeys().empty());
  config.CheckNoUnusedKeys();
  // Nested sections read directly by a dotted path.
  test_stage::WindowOptions w;
  config.Read("mvs.window", &w);
  EXPECT_FLOAT_EQ(w.sigma, 0.35f);
}

TEST(Config, UnknownKeysAreReportedWithTheirLines) {
  const Config config = Config::FromString(
      "mvs:\n"
      "  num_iterations: 2\n"
      "  num_iteration: 5\n"
      "  window:\n"
      "    radius: 3\n"
      "    sigmaa: 1\n"
      "fusion:\n"
      "  min_views: 3\n",
      "run.yaml");
  StageOptions o;
  config.Read("mvs", &o);
  EXPECT_EQ(o.num_iterations, 2);
  EXPECT_EQ(config.UnusedKeys(),
            std::vector<std::string>({"mvs.num_iteration", "mvs.window.sigmaa", "fusion"}));
  ExpectInputError([&] { config.CheckNoUnusedKeys(); }, "run.yaml",
                   "unknown keys 'mvs.num_iteration' (line 3), 'mvs.window.sigmaa' (line 6), "
                   "'fusion' (line 7)");
  const Config one = Config::FromString("mvs:\n  foo: 1\n", "one.yaml");
  one.Read("mvs", &o);
  ExpectInputError([&] { one.CheckNoUnusedKeys(); }, "one.yaml", "unknown key 'mvs.foo' (line 2)");
  // Sections of other commands, never read here, are left to them; unknown keys of the sections
  // read and unknown sections are still errors.
  EXPECT_THROW(config.CheckNoUnusedKeys({"fusion"}), InputError);
  const Config shared = Config::FromString(
      "mvs:\n  num_iterations: 2\nfusion:\n  min_views: 3\nfusoin:\n  min_views: 3\n", "s.yaml");
  shared.Read("mvs", &o);
  ExpectInputError([&] { shared.CheckNoUnusedKeys({"fusion"}); }, "s.yaml",
                   "unknown key 'fusoin' (line 5)");
  const Config clean =
      Config::FromString("mvs:\n  num_iterations: 2\nfusion:\n  min_views: 3\n", "c.yaml");
  clean.Read("mvs", &o);
  EXPECT_NO_THROW(clean.CheckNoUnusedKeys({"fusion"}));
}

TEST(Config, LineOfAKey) {
  const Config config = Config::FromString(
      "# comment\nmvs:\n  num_iterations: 3\n  patchmatch:\n    window: 5\ntop: 1\n", "c.yaml");
  EXPECT_EQ(config.Line("mvs.num_iterations"), 3);
  EXPECT_EQ(config.Line("mvs.patchmatch.window"), 5);
  EXPECT_EQ(config.Line("top"), 6);
  EXPECT_EQ(config.Line("mvs.absent"), 0);
  EXPECT_EQ(config.Line("absent.key"), 0);
  EXPECT_EQ(Config().Line("mvs.num_iterations"), 0);
}

TEST(Config, TypeErrorsNameFileKeyAndLine) {
  StageOptions o;
  struct Case {
    const char* yaml;
    const char* problem;
  };
  const Case cases[] = {
      {"mvs:\n  num_iterations: many\n",
       "key 'mvs.num_iterations' (line 2): expected an integer, found 'many'"},
      {"mvs:\n  num_iterations: 2.5\n", "expected an integer, found '2.5'"},
      {"mvs:\n  num_iterations: 99999999999\n", "expected an integer, found '99999999999'"},
      {"mvs:\n  min_depth: near\n",
       "key 'mvs.min_depth' (line 2): expected a number, found 'near'"},
      {"mvs:\n  min_depth: .nan\n", "expected a number"},
      {"mvs:\n  max_depth: 1e50\n", "expected a number in float range"},
      {"mvs:\n  geometric: maybe\n", "expected true or false, found 'maybe'"},
      {"mvs:\n  seed: -1\n", "expected an integer >= 0, found '-1'"},
      {"mvs:\n  backend: opencl\n",
       "key 'mvs.backend' (line 2): 'opencl' is not a valid value (the default is 'cpu')"},
      {"mvs:\n  num_iterations: [1, 2]\n", "expected a single value, found a list"},
      {"mvs:\n  window: 3\n", "section 'mvs.window' (line 2): expected a map of keys"},
      {"mvs: 3\n", "section 'mvs' (line 1): expected a map of keys"},
  };
  for (const Case& c : cases) {
    const Config config = Config::FromString(c.yaml, "bad.yaml");
    ExpectInputError([&] { config.Read("mvs", &o); }, "bad.yaml", c.problem);
  }
  ExpectInputError([] { Config::FromString("mvs:\n  a: [1, 2\n", "syntax.yaml"); }, "syntax.yaml",
                   "YAML syntax error");
  ExpectInputError([] { Config::FromString("- 1\n- 2\n", "list.yaml"); }, "list.yaml",
                   "expected a map of sections at the top level");
  ExpectInputError([] { Config::FromString("mvs:\n  a: 1\n  a: 2\n", "twice.yaml"); }, "twice.yaml",
                   "key 'mvs.a' appears twice (lines 2 and 3)");
}

// A device or a huge file given as the config is refused after 16 MiB instead of being read
// without end (`--config /dev/zero`).
TEST(Config, AnEndlessFileIsRefused) {
  if (!std::filesystem::exists("/dev/zero")) GTEST_SKIP() << "no /dev/zero here";
  try {
    Config::Load("/dev/zero");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/dev/zero"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("larger than"), std::string::npos) << e.what();
  }
}

TEST(Config, FilesAndToYamlRoundTrip) {
  const std::string dir = testing::TempDir("config");
  ExpectInputError([&] { Config::Load(dir + "/none.yaml"); }, dir + "/none.yaml", "No such file");
  StageOptions o;
  o.num_iterations = 11;
  o.min_depth = 0.1;
  o.max_depth = 1.0f / 3;
  o.name = "say \"hi\"\\";
  o.seed = 7;
  o.backend = Backend::kCuda;
  o.window.radius = 9;
  const std::string yaml = ToYaml("mvs", o) + ToYaml("dataset", DatasetOptions());
  EXPECT_NE(yaml.find("mvs:\n  num_iterations: 11\n  min_depth: 0.1\n"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("  backend: cuda\n  window:\n    radius: 9\n"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("dataset:\n  format: auto\n"), std::string::npos) << yaml;
  WriteBytes(dir + "/run.yaml", yaml);
  const Config config = Config::Load(dir + "/run.yaml");
  StageOptions back;
  config.Read("mvs", &back);
  EXPECT_EQ(back.num_iterations, 11);
  EXPECT_EQ(back.min_depth, 0.1);
  EXPECT_EQ(back.max_depth, 1.0f / 3);
  EXPECT_EQ(back.name, o.name);
  EXPECT_EQ(back.seed, 7u);
  EXPECT_EQ(back.backend, Backend::kCuda);
  EXPECT_EQ(back.window.radius, 9);
  DatasetOptions d;
  config.Read("dataset", &d);
  config.CheckNoUnusedKeys();
  EXPECT_EQ(config.source(), dir + "/run.yaml");
  // Empty files are empty configs.
  WriteBytes(dir + "/empty.yaml", "# nothing yet\n");
  const Config empty = Config::Load(dir + "/empty.yaml");
  StageOptions defaults;
  empty.Read("mvs", &defaults);
  EXPECT_EQ(defaults.num_iterations, 3);
  EXPECT_TRUE(empty.UnusedKeys().empty());
}

}  // namespace
}  // namespace urbanmvs::io
