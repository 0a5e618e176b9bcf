// `urbanmvs depth`: the command function on a small synthetic street written in the KITTI layout:
// the files it writes, the refiner of the config's refine: section, and the one-line errors for
// bad input.
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "args.h"
#include "run_command.h"
#include "test_data.h"
#include "tiny_street.h"
#include "urbanmvs/core/error.h"
#include "urbanmvs/io/depth_io.h"

namespace urbanmvs::cli {
int RunDepth(int argc, char** argv);
}

namespace urbanmvs::cli {
namespace {

namespace fs = std::filesystem;

int Depth(std::vector<std::string> args, std::string* out = nullptr) {
  return ::urbanmvs::testing::RunCommand(RunDepth, "depth", std::move(args), out);
}

template <class E>
std::string ErrorOf(std::vector<std::string> args) {
  return ::urbanmvs::testing::CommandError<E>(RunDepth, "depth", std::move(args));
}

// A 160 x 48 street of 4 frames and a one-scale schedule, written once.
struct Files {
  std::string dir, street, config;
};
const Files& StreetFiles() {
  static const Files files = [] {
    Files f;
    f.dir = urbanmvs::testing::TempDir("depth_cmd");
    f.street = urbanmvs::testing::WriteTinyStreet(f.dir);
    f.config = f.dir + "/fast.yaml";
    std::ofstream(f.config) << "patch_match:\n  min_depth: 1.0\n  max_depth: 80.0\n"
                               "  num_scales: 1\n  num_photo_iterations: 2\n"
                               "  num_planar_iterations: 0\n  num_geom_iterations: 0\n"
                               "refine:\n  num_iterations: 20\n";
    return f;
  }();
  return files;
}

std::string WriteConfig(const std::string& name, const std::string& text) {
  const std::string path = StreetFiles().dir + "/" + name;
  std::ofstream(path) << text;
  return path;
}

TEST(DepthCommand, WritesEveryMapOfEveryFrame) {
  const Files& f = StreetFiles();
  const std::string out = f.dir + "/out_all";
  std::string printed;
  ASSERT_EQ(Depth({f.street, "--config", f.config, "--out", out, "--quiet"}, &printed), 0);
  EXPECT_NE(printed.find("depth maps of 4 frames"), std::string::npos) << printed;
  for (int i = 0; i < 4; ++i) {
    char name[16];
    std::snprintf(name, sizeof(name), "%06d", i);
    for (const std::string& file :
         {"depth/" + std::string(name) + ".depth.bin", "depth/" + std::string(name) + ".png",
          "normal/" + std::string(name) + ".normal.bin", "cost/" + std::string(name) + ".cost.bin",
          "preview/" + std::string(name) + ".png"}) {
      EXPECT_TRUE(fs::exists(out + "/" + file)) << file;
    }
    const ImageF depth = io::ReadColmapArray(out + "/depth/" + name + ".depth.bin");
    ASSERT_EQ(depth.width(), 160);
    ASSERT_EQ(depth.height(), 48);
    int valid = 0;
    for (size_t k = 0; k < depth.num_pixels(); ++k) valid += depth.data()[k] > 0.f;
    EXPECT_GT(valid, static_cast<int>(depth.num_pixels() / 2)) << name;
  }
}

// patch_match.refine (on by default) runs the config's refiner after the level: the maps differ
// from a run with it off, and the refine: section's keys are accepted.
TEST(DepthCommand, AppliesTheRefinerOfTheConfig) {
  const Files& f = StreetFiles();
  const std::string no_ref = WriteConfig(
      "no_ref.yaml",
      "patch_match:\n  min_depth: 1.0\n  max_depth: 80.0\n  num_scales: 1\n"
      "  num_photo_iterations: 2\n  num_planar_iterations: 0\n  num_geom_iterations: 0\n"
      "  refine: false\n");
  const std::string a = f.dir + "/out_ref", b = f.dir + "/out_noref";
  ASSERT_EQ(Depth({f.street, "--config", f.config, "--out", a, "--frames", "1:2", "--quiet"}), 0);
  ASSERT_EQ(Depth({f.street, "--config", no_ref, "--out", b, "--frames", "1:2", "--quiet"}), 0);
  const ImageF ref = io::ReadColmapArray(a + "/depth/000001.depth.bin");
  const ImageF raw = io::ReadColmapArray(b + "/depth/000001.depth.bin");
  ASSERT_TRUE(ref.SameShape(raw));
  int changed = 0;
  for (size_t k = 0; k < ref.num_pixels(); ++k) changed += ref.data()[k] != raw.data()[k];
  EXPECT_GT(changed, static_cast<int>(ref.num_pixels() / 10));
}

// One config file serves every command: sections other commands read are left alone, a misspelt
// section is not.
TEST(DepthCommand, AcceptsTheSectionsOfOtherCommands) {
  const Files& f = StreetFiles();
  std::ifstream in(f.config);
  const std::string fast((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string shared =
      WriteConfig("shared.yaml", fast + "fusion:\n  min_views: 2\nmap:\n  tile_size: 20.0\n");
  EXPECT_EQ(Depth({f.street, "--config", shared, "--out", f.dir + "/out_shared", "--frames", "1:2",
                   "--quiet"}),
            0);
  const std::string typo = WriteConfig("section_typo.yaml", fast + "fusoin:\n  min_views: 2\n");
  const std::string e = ErrorOf<InputError>({f.street, "--config", typo, "--out", f.dir + "/x"});
  EXPECT_NE(e.find("unknown key 'fusoin'"), std::string::npos) << e;
}

TEST(DepthCommand, BadInputGivesOneLineErrors) {
  const Files& f = StreetFiles();
  const std::string out = f.dir + "/out_bad";
  EXPECT_NE(ErrorOf<InputError>({f.dir + "/missing", "--out", out}).find("missing"),
            std::string::npos);
  EXPECT_NE(ErrorOf<UsageError>({f.street}).find("--out"), std::string::npos);
  EXPECT_NE(ErrorOf<UsageError>({f.street, "--out", out, "--backend", "tpu"}).find("tpu"),
            std::string::npos);
  const std::string typo = WriteConfig("typo.yaml", "refine:\n  num_iteration: 5\n");
  const std::string e = ErrorOf<InputError>({f.street, "--config", typo, "--out", out});
  EXPECT_NE(e.find("typo.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("refine.num_iteration"), std::string::npos) << e;
  // A value out of range names the file and the key's line (it used to name neither).
  const std::string bad =
      WriteConfig("bad_refine.yaml", "# comment\nrefine:\n  num_iterations: 0\n");
  const std::string bad_error = ErrorOf<InputError>({f.street, "--config", bad, "--out", out});
  EXPECT_NE(bad_error.find("bad_refine.yaml: line 3: refine.num_iterations"), std::string::npos)
      << bad_error;
  const std::string sources = WriteConfig("bad_sources.yaml", "patch_match:\n  num_sources: 99\n");
  const std::string sources_error =
      ErrorOf<InputError>({f.street, "--config", sources, "--out", out});
  EXPECT_NE(sources_error.find("bad_sources.yaml: line 2: patch_match.num_sources: must be <= 8"),
            std::string::npos)
      << sources_error;
  // 48 rows are too few for 3 scales (64 needed): the error names the dataset and the frame.
  const std::string scales = WriteConfig("three_scales.yaml", "patch_match:\n  num_scales: 3\n");
  const std::string small = ErrorOf<InputError>({f.street, "--config", scales, "--out", out});
  EXPECT_NE(small.find(f.street + ": frame 000000.png: image 160x48 is too small for 3 scales"),
            std::string::npos)
      << small;
  const std::string range = ErrorOf<InputError>({f.street, "--out", out, "--frames", "7:9"});
  EXPECT_NE(range.find("no frames"), std::string::npos) << range;
  // Numbers beyond int are refused, not wrapped (4294967297 used to run frame 1).
  const std::string wrap =
      ErrorOf<UsageError>({f.street, "--out", out, "--frames", "4294967297:4294967298"});
  EXPECT_NE(wrap.find("out of range"), std::string::npos) << wrap;
  // One frame has no source: an error naming the dataset and the reason (it used to hang).
  const std::string single =
      ErrorOf<InputError>({f.street, "--config", f.config, "--out", out, "--frames", "2:2"});
  EXPECT_NE(single.find(f.street), std::string::npos) << single;
  EXPECT_NE(single.find("no frame could be reconstructed"), std::string::npos) << single;
  EXPECT_NE(single.find("min_baseline"), std::string::npos) << single;
}

}  // namespace
}  // namespace urbanmvs::cli
