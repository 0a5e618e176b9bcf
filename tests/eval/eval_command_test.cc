// `urbanmvs eval`: the command function run on small files written here, checking the printed
// table, the JSON numbers and the one-line errors for bad input.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "args.h"
#include "run_command.h"
#include "test_data.h"
#include "urbanmvs/core/error.h"
#include "urbanmvs/io/depth_io.h"
#include "urbanmvs/io/image_io.h"

namespace urbanmvs::cli {
int RunEval(int argc, char** argv);
}

namespace urbanmvs::eval {
namespace {

// Runs `urbanmvs eval ARGS...` in-process; returns the exit code and what it printed.
int Eval(std::vector<std::string> args, std::string* out = nullptr) {
  return ::urbanmvs::testing::RunCommand(cli::RunEval, "eval", std::move(args), out);
}

// The InputError message of a failing run ("" if it did not fail that way).
std::string EvalError(std::vector<std::string> args) {
  return ::urbanmvs::testing::CommandError<InputError>(cli::RunEval, "eval", std::move(args));
}

// A KITTI-style depth PNG: 16 bits, depth * 256, 0 = none.
void WriteDepthPng(const std::string& path, int w, int h, const std::vector<float>& depth) {
  ImageU16 png(w, h);
  for (int i = 0; i < w * h; ++i)
    png.data()[i] = static_cast<uint16_t>(std::lround(depth[i] * 256));
  io::WritePng16(path, png);
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The number after "key": in the JSON text following `anchor` (e.g. "\"mean\"").
double JsonNumberAfter(const std::string& json, const std::string& anchor, const std::string& key) {
  const size_t a = json.find(anchor);
  if (a == std::string::npos) return NAN;
  const size_t k = json.find("\"" + key + "\": ", a);
  if (k == std::string::npos) return NAN;
  return std::strtod(json.c_str() + k + key.size() + 4, nullptr);
}

class EvalCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = testing::TempDir("eval_command");
    pred_ = dir_ + "/pred";
    gt_ = dir_ + "/gt";
    std::filesystem::create_directories(pred_);
    std::filesystem::create_directories(gt_);
    // Frame 10: the hand-computed case of depth_metrics_test (abs_rel 0.15, sq_rel 0.55, rmse
    // sqrt(29/3)).
    WriteDepthPng(gt_ + "/000010.png", 2, 2, {10, 20, 5, 0});
    WriteDepthPng(pred_ + "/000010.png", 2, 2, {12, 15, 5, 7});
    // Frame 11: half the GT predicted, 10% off: completeness 0.5, abs_rel 0.1, rmse 1.
    WriteDepthPng(gt_ + "/000011.png", 2, 2, {10, 10, 10, 10});
    WriteDepthPng(pred_ + "/000011.png", 2, 2, {11, 0, 0, 9});
    // Frame 12: ground truth only (not predicted, not scored).
    WriteDepthPng(gt_ + "/000012.png", 2, 2, {10, 10, 10, 10});
  }
  std::string dir_, pred_, gt_;
};

TEST_F(EvalCommand, PrintsTheTableAndWritesJson) {
  const std::string json_path = dir_ + "/metrics.json";
  std::string out;
  ASSERT_EQ(Eval({pred_, gt_, "--json", json_path}, &out), 0);
  EXPECT_NE(out.find("  compl  AbsRel   SqRel    RMSE  RMSElog     d1     d2     d3"),
            std::string::npos)
      << out;
  EXPECT_NE(out.find("000010    1.000   0.150   0.550   3.109"), std::string::npos) << out;
  EXPECT_NE(out.find("000011    0.500   0.100   0.100   1.000"), std::string::npos) << out;
  EXPECT_NE(out.find("1 ground-truth frame(s)"), std::string::npos) << out;

  const std::string json = ReadText(json_path);
  EXPECT_EQ(JsonNumberAfter(json, "\"num_frames\"", "num_frames"), 2);
  EXPECT_EQ(JsonNumberAfter(json, "\"num_scored_frames\"", "num_scored_frames"), 2);
  // Means over the two frames: completeness (1 + 0.5) / 2, abs_rel (0.15 + 0.1) / 2,
  // sq_rel (0.55 + 0.1) / 2 (frame 11: 1/10 per pixel), rmse (sqrt(29/3) + 1) / 2, delta1 (2/3 + 1)
  // / 2.
  EXPECT_NEAR(JsonNumberAfter(json, "\"mean\"", "completeness"), 0.75, 1e-12);
  EXPECT_NEAR(JsonNumberAfter(json, "\"mean\"", "abs_rel"), 0.125, 1e-12);
  EXPECT_NEAR(JsonNumberAfter(json, "\"mean\"", "sq_rel"), 0.325, 1e-12);
  EXPECT_NEAR(JsonNumberAfter(json, "\"mean\"", "rmse"), (std::sqrt(29.0 / 3) + 1) / 2, 1e-12);
  EXPECT_NEAR(JsonNumberAfter(json, "\"mean\"", "delta1"), (2.0 / 3 + 1) / 2, 1e-12);
  EXPECT_EQ(JsonNumberAfter(json, "\"mean\"", "num_gt"), 7);
  EXPECT_EQ(JsonNumberAfter(json, "\"mean\"", "num_evaluated"), 5);
  EXPECT_NEAR(JsonNumberAfter(json, "\"name\": \"000010\"", "rmse"), std::sqrt(29.0 / 3), 1e-12);
  EXPECT_NEAR(JsonNumberAfter(json, "\"name\": \"000011\"", "completeness"), 0.5, 1e-12);
}

ImageF Map(int w, int h, const std::vector<float>& values) {
  ImageF image(w, h);
  for (int i = 0; i < w * h; ++i) image.data()[i] = values[i];
  return image;
}

TEST_F(EvalCommand, ColmapBinAndPfmAreMatchedByFrameName) {
  // COLMAP's two maps of frame 10 in one folder: the geometric one is scored; GT as PFM.
  const std::string colmap = dir_ + "/depth_maps", pfm = dir_ + "/gt_pfm";
  std::filesystem::create_directories(colmap);
  std::filesystem::create_directories(pfm);
  io::WriteColmapArray(colmap + "/000010.png.geometric.bin", Map(2, 2, {12, 15, 5, 7}));
  io::WriteColmapArray(colmap + "/000010.png.photometric.bin", Map(2, 2, {1, 1, 1, 1}));
  io::WritePfm(pfm + "/000010.pfm", Map(2, 2, {10, 20, 5, 0}));
  const std::string json_path = dir_ + "/formats.json";
  ASSERT_EQ(Eval({colmap, pfm, "--json", json_path}), 0);
  const std::string json = ReadText(json_path);
  EXPECT_EQ(JsonNumberAfter(json, "\"num_frames\"", "num_frames"), 1);
  EXPECT_NEAR(JsonNumberAfter(json, "\"mean\"", "abs_rel"), 0.15, 1e-12);
  EXPECT_NEAR(JsonNumberAfter(json, "\"mean\"", "sq_rel"), 0.55, 1e-12);

  // A float map and its 16-bit PNG (as `urbanmvs depth` writes them): the float map is scored.
  WriteDepthPng(pfm + "/000010.png", 2, 2, {1, 1, 1, 0});
  ASSERT_EQ(Eval({colmap, pfm, "--json", json_path}), 0);
  EXPECT_NEAR(JsonNumberAfter(ReadText(json_path), "\"mean\"", "abs_rel"), 0.15, 1e-12);
  // Two float maps of one frame: ambiguous.
  std::filesystem::remove(pfm + "/000010.png");
  io::WriteColmapArray(pfm + "/000010.depth.bin", Map(2, 2, {10, 20, 5, 0}));
  EXPECT_EQ(EvalError({colmap, pfm}), pfm +
                                          ": two depth files for frame 000010: 000010.depth.bin "
                                          "and 000010.pfm (keep one per frame)");
  std::filesystem::remove(pfm + "/000010.depth.bin");
  // A 3-channel PFM is not a depth map.
  io::WritePfm(pfm + "/000010.pfm", ImageF(2, 2, 3, 1.0f));
  EXPECT_EQ(EvalError({colmap, pfm}),
            pfm + "/000010.pfm: a depth map has 1 channel, this file has 3");
}

TEST_F(EvalCommand, MaxDepthClamps) {
  // With a 10.5 m cap, frame 11's 11 m prediction for 10 m becomes 10.5 (5% off) and its 9 m one
  // stays (10% off): abs_rel (0.05 + 0.1) / 2 = 0.075.
  const std::string json_path = dir_ + "/capped.json";
  ASSERT_EQ(Eval({pred_, gt_, "--max-depth", "10.5", "--json", json_path}), 0);
  const std::string json = ReadText(json_path);
  EXPECT_EQ(JsonNumberAfter(json, "\"max_depth\"", "max_depth"), 10.5);
  EXPECT_NEAR(JsonNumberAfter(json, "\"name\": \"000011\"", "abs_rel"), 0.075, 1e-12);
}

TEST_F(EvalCommand, SingleFilesArePairedWhateverTheirNames) {
  const std::string json_path = dir_ + "/single.json";
  ASSERT_EQ(Eval({pred_ + "/000011.png", gt_ + "/000012.png", "--json", json_path}), 0);
  // Against frame 12's GT (all 10): the same numbers as frame 11.
  EXPECT_NEAR(JsonNumberAfter(ReadText(json_path), "\"mean\"", "abs_rel"), 0.1, 1e-12);
}

TEST_F(EvalCommand, PreviewsAreWritten) {
  const std::string previews = dir_ + "/previews";
  ASSERT_EQ(Eval({pred_, gt_, "--preview", previews}), 0);
  const ImageU8 pred = io::ReadImage(previews + "/000010_pred.png");
  EXPECT_EQ(pred.channels(), 3);
  EXPECT_EQ(pred.width(), 2);
  const ImageU8 gt = io::ReadImage(previews + "/000010_gt.png");
  for (int c = 0; c < 3; ++c) EXPECT_EQ(gt(1, 1, c), 0);  // no GT there: black
  EXPECT_EQ(io::ReadImage(previews + "/000011_error.png").channels(), 3);
}

TEST_F(EvalCommand, BadInputNamesTheFile) {
  // Missing folder.
  EXPECT_EQ(EvalError({dir_ + "/nope", gt_}), dir_ + "/nope: does not exist");
  EXPECT_EQ(EvalError({pred_, dir_ + "/nope"}), dir_ + "/nope: does not exist");
  // Size mismatch between PRED and GT.
  WriteDepthPng(pred_ + "/000011.png", 3, 2, {1, 1, 1, 1, 1, 1});
  std::string error = EvalError({pred_, gt_});
  EXPECT_EQ(error.rfind(pred_ + "/000011.png: prediction is 3x2 but its ground truth " + gt_ +
                            "/000011.png is 2x2",
                        0),
            0u)
      << error;
  // Corrupt file.
  std::ofstream(pred_ + "/000011.png") << "not a png";
  error = EvalError({pred_, gt_});
  EXPECT_EQ(error.rfind(pred_ + "/000011.png: ", 0), 0u) << error;
  EXPECT_EQ(error.find('\n'), std::string::npos) << error;
  // A predicted frame without ground truth.
  std::filesystem::remove(pred_ + "/000011.png");
  WriteDepthPng(pred_ + "/000099.png", 2, 2, {1, 1, 1, 1});
  error = EvalError({pred_, gt_});
  EXPECT_EQ(error, pred_ + "/000099.png: no ground truth for frame 000099 in " + gt_);
  // A folder without depth files.
  const std::string empty = dir_ + "/empty";
  std::filesystem::create_directories(empty);
  EXPECT_EQ(EvalError({empty, gt_}), empty + ": no depth files (.png, .bin, .pfm) in the folder");
  // A file with an extension that is not a depth format.
  std::ofstream(dir_ + "/depth.txt") << "1 2 3";
  error = EvalError({dir_ + "/depth.txt", gt_ + "/000010.png"});
  EXPECT_EQ(error.rfind(dir_ + "/depth.txt: unknown depth format", 0), 0u) << error;
}

TEST_F(EvalCommand, UsageErrors) {
  EXPECT_THROW(Eval({pred_}), cli::UsageError);
  EXPECT_THROW(Eval({pred_, gt_, "--max-depth", "-3"}), cli::UsageError);
  EXPECT_THROW(Eval({pred_, gt_, "--bogus", "1"}), cli::UsageError);
  std::string out;
  EXPECT_EQ(Eval({"--help"}, &out), 0);
  EXPECT_NE(out.find("usage: urbanmvs eval PRED GT"), std::string::npos);
}

TEST_F(EvalCommand, KittiFolderAsGroundTruth) {
  URBANMVS_REQUIRE_DATA(kitti, "kitti_odometry_04");
  // A constant 10 m prediction for frame 0 at the size of image_2.
  WriteDepthPng(pred_ + "/000000.png", 1226, 370, std::vector<float>(1226 * 370, 10.0f));
  std::filesystem::remove(pred_ + "/000010.png");
  std::filesystem::remove(pred_ + "/000011.png");
  const std::string json_path = dir_ + "/kitti.json";
  std::string out;
  ASSERT_EQ(Eval({pred_, kitti, "--json", json_path}, &out), 0);
  std::printf("%s", out.c_str());
  const std::string json = ReadText(json_path);
  const double num_gt = JsonNumberAfter(json, "\"mean\"", "num_gt");
  EXPECT_GE(num_gt, 12000);
  EXPECT_LE(num_gt, 30000);
  EXPECT_DOUBLE_EQ(JsonNumberAfter(json, "\"mean\"", "completeness"), 1.0);
  // A constant is a poor depth map of a road scene.
  EXPECT_GT(JsonNumberAfter(json, "\"mean\"", "abs_rel"), 0.3);

  // Wrong size against the KITTI camera; a file name that is not a frame number.
  WriteDepthPng(pred_ + "/000000.png", 100, 50, std::vector<float>(100 * 50, 10.0f));
  std::string error = EvalError({pred_, kitti});
  EXPECT_EQ(error.rfind(pred_ + "/000000.png: prediction is 100x50 but its ground truth", 0), 0u)
      << error;
  std::filesystem::remove(pred_ + "/000000.png");
  WriteDepthPng(pred_ + "/left.png", 2, 2, {1, 1, 1, 1});
  error = EvalError({pred_, kitti});
  EXPECT_EQ(error.rfind(pred_ + "/left.png: the file name must be a KITTI frame number", 0), 0u)
      << error;
}

}  // namespace
}  // namespace urbanmvs::eval
