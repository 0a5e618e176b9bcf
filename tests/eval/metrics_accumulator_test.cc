#include "urbanmvs/eval/metrics_accumulator.h"

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace urbanmvs::eval {
namespace {

ImageF Filled(int n, float value) { return ImageF(n, 1, 1, value); }

TEST(MetricsAccumulator, AveragesPerImageThenOverImages) {
  MetricsAccumulator acc;
  // A: 1 pixel, prediction 15 for 10: abs_rel 0.5, rmse 5.
  acc.Add("A", ComputeDepthMetrics(Filled(1, 15), Filled(1, 10)));
  // B: 3 pixels, prediction 11 for 10: abs_rel 0.1, rmse 1.
  acc.Add("B", ComputeDepthMetrics(Filled(3, 11), Filled(3, 10)));
  const DepthMetrics mean = acc.Mean();
  // Per image then over images: (0.5 + 0.1) / 2 = 0.3 and (5 + 1) / 2 = 3. Pooling the 4 pixels
  // would give (0.5 + 3 * 0.1) / 4 = 0.2 and sqrt((25 + 3) / 4) = 2.65: the test tells the two
  // apart.
  EXPECT_NEAR(mean.abs_rel, 0.3, 1e-12);
  EXPECT_NEAR(mean.rmse, 3.0, 1e-12);
  // sq_rel: A 25/10 = 2.5, B 1/10 = 0.1 -> 1.3.
  EXPECT_NEAR(mean.sq_rel, 1.3, 1e-12);
  // delta1: A ratio 1.5 -> 0, B ratio 1.1 -> 1 -> 0.5; delta2: both -> 1.
  EXPECT_DOUBLE_EQ(mean.delta1, 0.5);
  EXPECT_DOUBLE_EQ(mean.delta2, 1.0);
  EXPECT_DOUBLE_EQ(mean.completeness, 1.0);
  EXPECT_EQ(mean.num_gt, 4u);
  EXPECT_EQ(mean.num_evaluated, 4u);
  EXPECT_EQ(acc.num_frames(), 2);
  EXPECT_EQ(acc.NumScoredFrames(), 2);
}

TEST(MetricsAccumulator, FramesWithoutEvaluatedPixelsAreReportedNotDropped) {
  MetricsAccumulator acc;
  acc.Add("A", ComputeDepthMetrics(Filled(1, 15), Filled(1, 10)));  // abs_rel 0.5
  acc.Add("B", ComputeDepthMetrics(Filled(3, 11), Filled(3, 10)));  // abs_rel 0.1
  acc.Add("C", ComputeDepthMetrics(Filled(2, 0), Filled(2, 10)));   // GT, no prediction
  acc.Add("D", ComputeDepthMetrics(Filled(2, 7), Filled(2, 0)));    // no GT
  EXPECT_EQ(acc.num_frames(), 4);
  EXPECT_EQ(acc.NumScoredFrames(), 2);
  EXPECT_EQ(acc.FramesWithoutPrediction(), std::vector<std::string>{"C"});
  EXPECT_EQ(acc.FramesWithoutGroundTruth(), std::vector<std::string>{"D"});
  const DepthMetrics mean = acc.Mean();
  // Errors over A and B only; completeness over A, B, C: (1 + 1 + 0) / 3.
  EXPECT_NEAR(mean.abs_rel, 0.3, 1e-12);
  EXPECT_NEAR(mean.completeness, 2.0 / 3, 1e-12);
  EXPECT_EQ(mean.num_gt, 6u);
  EXPECT_EQ(mean.num_evaluated, 4u);
}

TEST(MetricsAccumulator, NothingScoredGivesNaN) {
  MetricsAccumulator acc;
  EXPECT_TRUE(std::isnan(acc.Mean().abs_rel));
  EXPECT_TRUE(std::isnan(acc.Mean().completeness));
  acc.Add("C", ComputeDepthMetrics(Filled(2, 0), Filled(2, 10)));
  EXPECT_TRUE(std::isnan(acc.Mean().rmse));
  EXPECT_DOUBLE_EQ(acc.Mean().completeness, 0.0);
}

}  // namespace
}  // namespace urbanmvs::eval
