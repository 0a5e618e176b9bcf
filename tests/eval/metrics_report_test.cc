#include "urbanmvs/eval/metrics_report.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "test_data.h"
#include "urbanmvs/core/error.h"
#include "urbanmvs/eval/depth_preview.h"
#include "urbanmvs/io/image_io.h"

namespace urbanmvs::eval {
namespace {

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

MetricsAccumulator TwoFramesOneEmpty() {
  MetricsAccumulator acc;
  // "a": 1 pixel, 15 for 10 (abs_rel 0.5, sq_rel 2.5, rmse 5); "b\"q": GT without prediction.
  acc.Add("a", ComputeDepthMetrics(ImageF(1, 1, 1, 15), ImageF(1, 1, 1, 10)));
  acc.Add("b\"q", ComputeDepthMetrics(ImageF(2, 1, 1, 0), ImageF(2, 1, 1, 10)));
  return acc;
}

TEST(MetricsToJson, HoldsTheNumbersAndNullForNaN) {
  EvalReportInfo info{"pred/", "gt\\dir", {}};
  const std::string json = MetricsToJson(TwoFramesOneEmpty(), info);
  EXPECT_NE(json.find("\"prediction\": \"pred/\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"ground_truth\": \"gt\\\\dir\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"min_depth\": 0.001,"), std::string::npos) << json;
  EXPECT_NE(json.find("\"max_depth\": 80,"), std::string::npos) << json;
  EXPECT_NE(json.find("\"num_frames\": 2,"), std::string::npos) << json;
  EXPECT_NE(json.find("\"num_scored_frames\": 1,"), std::string::npos) << json;
  EXPECT_NE(json.find("\"frames_without_prediction\": [\"b\\\"q\"]"), std::string::npos) << json;
  EXPECT_NE(json.find("\"frames_without_ground_truth\": []"), std::string::npos) << json;
  // Mean: completeness (1 + 0) / 2; errors from "a" alone.
  EXPECT_NE(json.find("\"mean\": {\"completeness\": 0.5, \"abs_rel\": 0.5, \"sq_rel\": 2.5, "
                      "\"rmse\": 5, \"rmse_log\": 0.40546510810816416, \"delta1\": 0, "
                      "\"delta2\": 1, \"delta3\": 1, \"num_gt\": 3, \"num_evaluated\": 1}"),
            std::string::npos)
      << json;
  EXPECT_NE(json.find("{\"name\": \"b\\\"q\", \"completeness\": 0, \"abs_rel\": null"),
            std::string::npos)
      << json;
}

TEST(WriteMetricsJson, WritesTheFileAndNamesAMissingFolder) {
  const std::string dir = testing::TempDir("eval_report");
  const std::string path = dir + "/metrics.json";
  const MetricsAccumulator acc = TwoFramesOneEmpty();
  WriteMetricsJson(path, acc, {});
  EXPECT_EQ(ReadText(path), MetricsToJson(acc, {}));
  // No temporary file is left beside it.
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    files += entry.is_regular_file();
  EXPECT_EQ(files, 1);
  try {
    WriteMetricsJson(dir + "/missing/metrics.json", acc, {});
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), dir + "/missing/metrics.json");
    EXPECT_NE(e.problem().find("does not exist"), std::string::npos) << e.what();
  }
}

TEST(FormatMetricsTable, ColumnsInBaselineOrderAndUnscoredFramesListed) {
  const std::string table = FormatMetricsTable(TwoFramesOneEmpty());
  std::istringstream lines(table);
  std::string header, row_a, row_b, mean;
  std::getline(lines, header);
  std::getline(lines, row_a);
  std::getline(lines, row_b);
  std::getline(lines, mean);
  EXPECT_EQ(header,
            "frame   compl  AbsRel   SqRel    RMSE  RMSElog     d1     d2     d3     GT px");
  EXPECT_EQ(row_a, "a       1.000   0.500   2.500   5.000    0.405  0.000  1.000  1.000         1");
  EXPECT_EQ(row_b,
            "b\"q     0.000       -       -       -        -      -      -      -         2");
  EXPECT_EQ(mean, "mean    0.500   0.500   2.500   5.000    0.405  0.000  1.000  1.000         3");
  EXPECT_NE(table.find("2 frames, 1 scored"), std::string::npos) << table;
  EXPECT_NE(table.find("not scored: b\"q (no prediction"), std::string::npos) << table;
}

TEST(WriteDepthPreview, WritesAnRgbPngWithTheColormap) {
  const std::string dir = testing::TempDir("eval_preview");
  ImageF depth(3, 2, 1, 0.0f);
  depth(0, 0) = 1;   // min -> Turbo 1 (144, 13, 0)
  depth(1, 0) = 80;  // max -> Turbo 0 (35, 23, 27)
  WriteDepthPreview(dir + "/depth.png", depth, 1, 80);
  const ImageU8 png = io::ReadImage(dir + "/depth.png");
  ASSERT_EQ(png.width(), 3);
  ASSERT_EQ(png.height(), 2);
  ASSERT_EQ(png.channels(), 3);
  EXPECT_EQ(png(0, 0, 0), 144);
  EXPECT_EQ(png(0, 0, 1), 13);
  EXPECT_EQ(png(0, 0, 2), 0);
  EXPECT_EQ(png(1, 0, 0), 35);
  EXPECT_EQ(png(1, 0, 1), 23);
  EXPECT_EQ(png(1, 0, 2), 27);
  for (int c = 0; c < 3; ++c) EXPECT_EQ(png(2, 1, c), 0);  // no depth: black

  ImageF gt(3, 2, 1, 10.0f);
  WriteErrorPreview(dir + "/error.png", depth, gt, 0.2);
  const ImageU8 error = io::ReadImage(dir + "/error.png");
  EXPECT_EQ(error(0, 0, 0), 144);  // |1 - 10| / 10 = 0.9 > 0.2: red end
  for (int c = 0; c < 3; ++c) EXPECT_EQ(error(2, 1, c), 0);
  EXPECT_THROW(WriteDepthPreview(dir + "/missing/depth.png", depth), InputError);
}

}  // namespace
}  // namespace urbanmvs::eval
