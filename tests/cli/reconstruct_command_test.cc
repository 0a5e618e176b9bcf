// `urbanmvs reconstruct` (the command function without the export, as urbanmvs-gpu has it) on a
// small synthetic street written in the KITTI layout: the map it writes, and with --previews each
// frame's depth preview and cost map, the files `urbanmvs view` shows beside the map.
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
#include "urbanmvs/io/image_io.h"

namespace urbanmvs::cli {
int RunReconstruct(int argc, char** argv);
}

namespace urbanmvs::cli {
namespace {

namespace fs = std::filesystem;

int Reconstruct(std::vector<std::string> args, std::string* out = nullptr) {
  return ::urbanmvs::testing::RunCommand(RunReconstruct, "reconstruct", std::move(args), out);
}

// A 160 x 48 street of 4 frames and a one-scale schedule, written once.
struct Files {
  std::string dir, street, config;
};
const Files& StreetFiles() {
  static const Files files = [] {
    Files f;
    f.dir = urbanmvs::testing::TempDir("reconstruct_cmd");
    f.street = urbanmvs::testing::WriteTinyStreet(f.dir);
    f.config = f.dir + "/fast.yaml";
    std::ofstream(f.config) << "patch_match:\n  backend: cpu\n  min_depth: 1.0\n  max_depth: 80.0\n"
                               "  num_scales: 1\n  num_photo_iterations: 2\n"
                               "  num_planar_iterations: 0\n  num_geom_iterations: 1\n"
                               "refine:\n  num_iterations: 10\n";
    return f;
  }();
  return files;
}

TEST(ReconstructCommand, PreviewsWriteEachFramesDepthPreviewAndCost) {
  const Files& f = StreetFiles();
  const std::string out = f.dir + "/map_previews";
  std::string printed;
  ASSERT_EQ(Reconstruct({f.street, "--config", f.config, "--out", out, "--previews", "--quiet"},
                        &printed),
            0);
  EXPECT_NE(printed.find("reconstructed"), std::string::npos) << printed;
  EXPECT_TRUE(fs::exists(out + "/run.txt"));
  for (int i = 0; i < 4; ++i) {
    char name[16];
    std::snprintf(name, sizeof(name), "%06d", i);
    const std::string preview = out + "/preview/" + name + ".png";
    ASSERT_TRUE(fs::exists(preview)) << preview;
    const ImageU8 image = io::ReadImage(preview);
    EXPECT_EQ(image.width(), 160);
    EXPECT_EQ(image.height(), 48);
    EXPECT_EQ(image.channels(), 3);
    const ImageF cost = io::ReadColmapArray(out + "/cost/" + name + ".cost.bin");
    ASSERT_TRUE(cost.SameShape(160, 48)) << name;
    int matched = 0;  // 1 - NCC in [0, 2]; most of the street matches
    for (size_t k = 0; k < cost.num_pixels(); ++k)
      matched += cost.data()[k] >= 0.f && cost.data()[k] < 1.f;
    EXPECT_GT(matched, static_cast<int>(cost.num_pixels() / 2)) << name;
  }
}

TEST(ReconstructCommand, WithoutPreviewsWritesNone) {
  const Files& f = StreetFiles();
  const std::string out = f.dir + "/map_plain";
  ASSERT_EQ(
      Reconstruct({f.street, "--config", f.config, "--out", out, "--frames", "0:2", "--quiet"}), 0);
  EXPECT_TRUE(fs::exists(out + "/run.txt"));
  EXPECT_FALSE(fs::exists(out + "/preview"));
  EXPECT_FALSE(fs::exists(out + "/cost"));
}

TEST(ReconstructCommand, TimelineWritesAChromeTraceAndPrintsTheStages) {
  const Files& f = StreetFiles();
  const std::string out = f.dir + "/map_timeline", trace = f.dir + "/trace.json";
  std::string printed;
  ASSERT_EQ(Reconstruct({f.street, "--config", f.config, "--out", out, "--frames", "0:2",
                         "--timeline", trace, "--quiet"},
                        &printed),
            0);
  EXPECT_NE(printed.find("timeline: " + trace), std::string::npos) << printed;
  EXPECT_NE(printed.find("photometric"), std::string::npos) << printed;
  std::ifstream in(trace);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text.rfind("{\"displayTimeUnit\"", 0), 0u) << text.substr(0, 80);
  for (const char* name : {"\"load\"", "\"photometric\"", "\"geometric\"", "\"refine\"",
                           "\"fusion\"", "\"map insert\"", "\"finalize\""})
    EXPECT_NE(text.find(name), std::string::npos) << name;
}

TEST(ReconstructCommand, AnUnwritableTimelineStopsBeforeTheRun) {
  const Files& f = StreetFiles();
  const std::string out = f.dir + "/map_bad_timeline";
  const std::string error = urbanmvs::testing::CommandError<InputError>(
      RunReconstruct, "reconstruct",
      {f.street, "--config", f.config, "--out", out, "--timeline", f.dir + "/no/such/dir/t.json"});
  EXPECT_NE(error.find("no/such/dir/t.json: cannot open the timeline file"), std::string::npos)
      << error;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace urbanmvs::cli
