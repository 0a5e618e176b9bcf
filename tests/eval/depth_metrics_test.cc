#include "urbanmvs/eval/depth_metrics.h"

#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "urbanmvs/core/error.h"

namespace urbanmvs::eval {
namespace {

ImageF Row(std::initializer_list<float> values) {
  ImageF image(static_cast<int>(values.size()), 1);
  int x = 0;
  for (float v : values) image(x++, 0) = v;
  return image;
}

TEST(DepthMetrics, MatchesHandComputedValues) {
  // 2x2, GT {10, 20, 5, none}, prediction {12, 15, 5, 7}: three GT pixels, all predicted.
  ImageF gt(2, 2), pred(2, 2);
  gt(0, 0) = 10, gt(1, 0) = 20, gt(0, 1) = 5, gt(1, 1) = 0;
  pred(0, 0) = 12, pred(1, 0) = 15, pred(0, 1) = 5, pred(1, 1) = 7;
  const DepthMetrics m = ComputeDepthMetrics(pred, gt);
  // (12, 10): |d|=2, d^2=4, 4/10=0.4, ratio 1.2 (< 1.25)
  // (15, 20): |d|=5, d^2=25, 25/20=1.25, ratio 4/3 (>= 1.25, < 1.5625)
  // (5, 5): all 0, ratio 1
  EXPECT_EQ(m.num_gt, 3u);
  EXPECT_EQ(m.num_evaluated, 3u);
  EXPECT_DOUBLE_EQ(m.completeness, 1.0);
  EXPECT_NEAR(m.abs_rel, (0.2 + 0.25 + 0.0) / 3, 1e-12);    // 0.15
  EXPECT_NEAR(m.sq_rel, (0.4 + 1.25 + 0.0) / 3, 1e-12);     // 0.55
  EXPECT_NEAR(m.rmse, std::sqrt((4.0 + 25.0) / 3), 1e-12);  // 3.1091
  const double l1 = std::log(12.0 / 10), l2 = std::log(15.0 / 20);
  EXPECT_NEAR(m.rmse_log, std::sqrt((l1 * l1 + l2 * l2) / 3), 1e-12);  // 0.19664
  EXPECT_NEAR(m.rmse_log, 0.196640, 1e-6);
  EXPECT_NEAR(m.delta1, 2.0 / 3, 1e-12);
  EXPECT_DOUBLE_EQ(m.delta2, 1.0);
  EXPECT_DOUBLE_EQ(m.delta3, 1.0);
}

TEST(DepthMetrics, ClampsPredictionAndGroundTruthTo1mmAnd80m) {
  // GT {100, 50, 0.002}, prediction {90, 200, 1e-5}. After clamping to [1e-3, 80]:
  // (80, 80): error 0; (80, 50): |d|=30, abs_rel 0.6, ratio 1.6 (d3 only: 1.5625 < 1.6 < 1.953);
  // (0.001, 0.002): abs_rel 0.5, ratio 2 (> 1.953125: no delta).
  const DepthMetrics m = ComputeDepthMetrics(Row({90, 200, 1e-5f}), Row({100, 50, 0.002f}));
  EXPECT_EQ(m.num_evaluated, 3u);
  EXPECT_NEAR(m.abs_rel, (0.0 + 0.6 + 0.5) / 3, 1e-7);                 // 0.36667
  EXPECT_NEAR(m.sq_rel, (0.0 + 900.0 / 50 + 1e-6 / 0.002) / 3, 1e-6);  // 6.00017
  EXPECT_NEAR(m.rmse, std::sqrt((0.0 + 900.0 + 1e-6) / 3), 1e-6);      // 17.3205
  EXPECT_NEAR(m.delta1, 1.0 / 3, 1e-12);
  EXPECT_NEAR(m.delta2, 1.0 / 3, 1e-12);
  EXPECT_NEAR(m.delta3, 2.0 / 3, 1e-12);

  // A configurable cap: at 40 m, (90, 100) and (200, 50) both become (40, 40).
  EvalOptions options;
  options.max_depth = 40;
  const DepthMetrics capped = ComputeDepthMetrics(Row({90, 200}), Row({100, 50}), options);
  EXPECT_DOUBLE_EQ(capped.abs_rel, 0.0);
  EXPECT_DOUBLE_EQ(capped.delta1, 1.0);
}

TEST(DepthMetrics, CompletenessCountsGroundTruthPixelsWithoutPrediction) {
  // GT at 5 pixels (the 6th is NaN = none); predictions missing (0, NaN, -1) at 3 of them.
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const ImageF gt = Row({10, 10, 10, 10, 10, nan});
  const ImageF pred = Row({11, 0, nan, 9, -1, 10});
  const DepthMetrics m = ComputeDepthMetrics(pred, gt);
  EXPECT_EQ(m.num_gt, 5u);
  EXPECT_EQ(m.num_evaluated, 2u);
  EXPECT_DOUBLE_EQ(m.completeness, 0.4);
  // Errors over the two evaluated pixels only: |1|/10 each.
  EXPECT_NEAR(m.abs_rel, 0.1, 1e-12);
  EXPECT_NEAR(m.rmse, 1.0, 1e-12);
}

TEST(DepthMetrics, MaskedPixelsAreNeitherGroundTruthNorEvaluated) {
  const ImageF gt = Row({10, 10, 10});
  const ImageF pred = Row({10, 20, 0});
  ImageU8 mask(3, 1, 1, 255);
  mask(1, 0) = 0;  // ignore the pixel with 100% error
  const DepthMetrics m = ComputeDepthMetrics(pred, gt, {}, mask);
  EXPECT_EQ(m.num_gt, 2u);
  EXPECT_EQ(m.num_evaluated, 1u);
  EXPECT_DOUBLE_EQ(m.completeness, 0.5);
  EXPECT_DOUBLE_EQ(m.abs_rel, 0.0);
}

TEST(DepthMetrics, EmptyCasesAreNaNNotZero) {
  const DepthMetrics no_prediction = ComputeDepthMetrics(Row({0, 0}), Row({10, 10}));
  EXPECT_EQ(no_prediction.num_gt, 2u);
  EXPECT_EQ(no_prediction.num_evaluated, 0u);
  EXPECT_DOUBLE_EQ(no_prediction.completeness, 0.0);
  EXPECT_TRUE(std::isnan(no_prediction.abs_rel));
  EXPECT_TRUE(std::isnan(no_prediction.delta1));
  const DepthMetrics no_gt = ComputeDepthMetrics(Row({5, 5}), Row({0, 0}));
  EXPECT_EQ(no_gt.num_gt, 0u);
  EXPECT_TRUE(std::isnan(no_gt.completeness));
}

TEST(DepthMetrics, SizeMismatchIsAnInputError) {
  try {
    ComputeDepthMetrics(ImageF(2, 2), ImageF(3, 2));
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "depth metrics: prediction is 2x2 but ground truth is 3x2");
  }
  EXPECT_THROW(ComputeDepthMetrics(ImageF(2, 2), ImageF(2, 2), {}, ImageU8(1, 2)), InputError);
  EXPECT_THROW(ComputeDepthMetrics(ImageF(2, 2, 3), ImageF(2, 2)), InputError);
}

TEST(EvalOptions, CheckNamesTheField) {
  std::string error;
  EXPECT_TRUE(EvalOptions().Check(&error));
  EvalOptions o;
  o.min_depth = 0;
  EXPECT_FALSE(o.Check(&error));
  EXPECT_EQ(error, "min_depth: must be > 0 (is 0)");
  o = EvalOptions();
  o.max_depth = 1e-4;
  EXPECT_FALSE(o.Check(&error));
  EXPECT_EQ(error.rfind("max_depth: must be > ", 0), 0u) << error;
  o = EvalOptions();
  o.max_depth = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(o.Check(&error));
  EXPECT_EQ(error.rfind("max_depth: must be finite", 0), 0u) << error;
}

}  // namespace
}  // namespace urbanmvs::eval
