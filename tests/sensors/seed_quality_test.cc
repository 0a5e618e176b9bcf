// The seed-quality controls: their statistics, exact counts and reproducibility.
#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "urbanmvs/sensors/seed_quality.h"

namespace urbanmvs::sensors {
namespace {

PinholeCamera Camera() {
  PinholeCamera c;
  c.width = 400;
  c.height = 200;
  c.fx = c.fy = 300;
  c.cx = 199.5;
  c.cy = 99.5;
  return c;
}

// n samples on a grid covering the image, depth `depth`.
SparseDepth Grid(int n, float depth) {
  SparseDepth s(n);
  for (int i = 0; i < n; ++i) {
    s[i].u = static_cast<float>(i % 400);
    s[i].v = static_cast<float>((i / 400) % 200);
    s[i].depth = depth;
  }
  return s;
}

TEST(SeedQuality, RelativeNoiseHasTheRequestedSigma) {
  const SparseDepth in = Grid(80000, 10.f);
  SeedQualityOptions o;
  o.depth_noise_percent = 5;
  const SparseDepth out = ApplySeedQuality(in, Camera(), o, 0);
  ASSERT_EQ(out.size(), in.size());
  double sum = 0, sum2 = 0;
  for (const DepthSample& s : out) {
    const double rel = (s.depth - 10.0) / 10.0;
    sum += rel;
    sum2 += rel * rel;
  }
  const double mean = sum / out.size(), sigma = std::sqrt(sum2 / out.size() - mean * mean);
  EXPECT_NEAR(mean, 0.0, 0.0006);  // 3 standard errors: 0.05 / sqrt(80000) = 0.00018
  EXPECT_NEAR(sigma, 0.05, 0.0008);
}

TEST(SeedQuality, MetricNoiseHasTheRequestedSigmaAndIsIndependentOfDepth) {
  for (const float depth : {5.f, 40.f}) {
    const SparseDepth in = Grid(80000, depth);
    SeedQualityOptions o;
    o.depth_noise_m = 0.3;
    const SparseDepth out = ApplySeedQuality(in, Camera(), o, 3);
    double sum = 0, sum2 = 0;
    for (const DepthSample& s : out) {
      sum += s.depth - depth;
      sum2 += (s.depth - depth) * (s.depth - depth);
    }
    const double mean = sum / out.size(), sigma = std::sqrt(sum2 / out.size() - mean * mean);
    EXPECT_NEAR(mean, 0.0, 0.004);
    EXPECT_NEAR(sigma, 0.3, 0.005);
  }
}

TEST(SeedQuality, TailOfTheGaussianNoiseIsGaussian) {
  const SparseDepth in = Grid(100000, 10.f);
  SeedQualityOptions o;
  o.depth_noise_percent = 2;
  const SparseDepth out = ApplySeedQuality(in, Camera(), o, 0);
  int beyond1 = 0, beyond2 = 0;
  for (const DepthSample& s : out) {
    const double z = std::abs(s.depth - 10.0) / 0.2;
    beyond1 += z > 1;
    beyond2 += z > 2;
  }
  EXPECT_NEAR(beyond1 / 1e5, 0.3173, 0.005);  // P(|Z| > 1)
  EXPECT_NEAR(beyond2 / 1e5, 0.0455, 0.002);  // P(|Z| > 2)
}

TEST(SeedQuality, OutliersAreExactlyTheFractionAndGross) {
  const SparseDepth in = Grid(10000, 20.f);
  SeedQualityOptions o;
  o.outlier_fraction = 0.1;
  const SparseDepth out = ApplySeedQuality(in, Camera(), o, 1);
  int outliers = 0, up = 0;
  for (const DepthSample& s : out) {
    const double ratio = s.depth / 20.0;
    if (std::abs(ratio - 1) < 1e-6) continue;
    ++outliers;
    up += ratio > 1;
    const double factor = ratio > 1 ? ratio : 1 / ratio;
    EXPECT_GE(factor, 1.25 - 1e-5);
    EXPECT_LE(factor, 3.0 + 1e-5);
  }
  EXPECT_EQ(outliers, 1000);
  EXPECT_NEAR(up, 500, 60);  // equal odds of too far and too near
}

TEST(SeedQuality, KeepsExactlyNAndLeavesTheRestUntouched) {
  const SparseDepth in = Grid(5000, 7.f);
  SeedQualityOptions o;
  o.max_samples = 300;
  SeedQualityStats stats;
  const SparseDepth out = ApplySeedQuality(in, Camera(), o, 0, &stats);
  EXPECT_EQ(out.size(), 300u);
  EXPECT_EQ(stats.num_dropped_count, 4700u);
  for (const DepthSample& s : out) EXPECT_EQ(s.depth, 7.f);
  // A uniform subset: about as many in the left half as in the right.
  int left = 0;
  for (const DepthSample& s : out) left += s.u < 200;
  EXPECT_NEAR(left, 150, 40);
  // More than there are: all of them.
  o.max_samples = 6000;
  EXPECT_EQ(ApplySeedQuality(in, Camera(), o, 0).size(), 5000u);
}

TEST(SeedQuality, DropsTheLowerHalfExactly) {
  const SparseDepth in = Grid(80000, 7.f);  // every pixel once
  SeedQualityOptions o;
  o.drop_x_min = 0;
  o.drop_x_max = 1;
  o.drop_y_min = 0.5;
  o.drop_y_max = 1;
  SeedQualityStats stats;
  const SparseDepth out = ApplySeedQuality(in, Camera(), o, 0, &stats);
  EXPECT_EQ(out.size(), 40000u);
  EXPECT_EQ(stats.num_dropped_region, 40000u);
  for (const DepthSample& s : out) EXPECT_LT(s.v, 100);
}

TEST(SeedQuality, DropsARectangleThenSubsamples) {
  const SparseDepth in = Grid(80000, 7.f);
  SeedQualityOptions o;
  o.drop_x_min = 0.25;
  o.drop_x_max = 0.5;  // columns 100..199
  o.drop_y_min = 0.0;
  o.drop_y_max = 0.5;  // rows 0..99
  o.max_samples = 1000;
  const SparseDepth out = ApplySeedQuality(in, Camera(), o, 0);
  EXPECT_EQ(out.size(), 1000u);
  for (const DepthSample& s : out) EXPECT_FALSE(s.u >= 100 && s.u < 200 && s.v < 100);
}

TEST(SeedQuality, IsReproducibleFromTheSeedAndDiffersAcrossSeedsAndFrames) {
  const SparseDepth in = Grid(2000, 10.f);
  SeedQualityOptions o;
  o.max_samples = 500;
  o.depth_noise_percent = 3;
  o.outlier_fraction = 0.05;
  o.seed = 42;
  const SparseDepth a = ApplySeedQuality(in, Camera(), o, 7);
  const SparseDepth b = ApplySeedQuality(in, Camera(), o, 7);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].u, b[i].u);
    EXPECT_EQ(a[i].depth, b[i].depth);
  }
  // First draws of a fixed seed, recorded once: the stream must not change across platforms or
  // releases.
  EXPECT_EQ(a.size(), 500u);
  EXPECT_EQ(a[0].u, 1.f);
  EXPECT_EQ(a[0].v, 0.f);
  EXPECT_FLOAT_EQ(a[0].depth, 10.0473709f);
  EXPECT_EQ(a[1].u, 9.f);
  EXPECT_FLOAT_EQ(a[1].depth, 9.77747536f);
  EXPECT_FLOAT_EQ(a[499].depth, 10.5011663f);
  o.seed = 43;
  const SparseDepth c = ApplySeedQuality(in, Camera(), o, 7);
  const SparseDepth d = ApplySeedQuality(in, Camera(), SeedQualityOptions(o), 8);
  int same_c = 0, same_d = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    same_c += a[i].depth == c[i].depth;
    same_d += c[i].depth == d[i].depth;
  }
  EXPECT_LT(same_c, 10);
  EXPECT_LT(same_d, 10);
}

TEST(SeedQuality, ChangingTheNoiseKeepsTheSubset) {
  const SparseDepth in = Grid(3000, 10.f);
  SeedQualityOptions o;
  o.max_samples = 100;
  const SparseDepth clean = ApplySeedQuality(in, Camera(), o, 2);
  o.depth_noise_percent = 10;
  const SparseDepth noisy = ApplySeedQuality(in, Camera(), o, 2);
  ASSERT_EQ(clean.size(), noisy.size());
  for (size_t i = 0; i < clean.size(); ++i) {
    EXPECT_EQ(clean[i].u, noisy[i].u);
    EXPECT_EQ(clean[i].v, noisy[i].v);
  }
}

TEST(SeedQuality, HugeNoiseDropsNonPositiveDepths) {
  const SparseDepth in = Grid(10000, 1.f);
  SeedQualityOptions o;
  o.depth_noise_m = 1.0;  // P(depth + N(0, 1) <= 0) = 15.9 %
  SeedQualityStats stats;
  const SparseDepth out = ApplySeedQuality(in, Camera(), o, 0, &stats);
  EXPECT_NEAR(stats.num_dropped_depth / 1e4, 0.1587, 0.015);
  for (const DepthSample& s : out) EXPECT_GT(s.depth, 0.f);
}

TEST(SeedQuality, CheckNamesTheField) {
  std::string error;
  SeedQualityOptions o;
  EXPECT_TRUE(o.Check(&error));
  EXPECT_TRUE(o.IsIdentity());
  o.outlier_fraction = 1.5;
  EXPECT_FALSE(o.Check(&error));
  EXPECT_NE(error.find("outlier_fraction"), std::string::npos) << error;
  o = SeedQualityOptions();
  o.max_samples = -2;
  EXPECT_FALSE(o.Check(&error));
  EXPECT_NE(error.find("max_samples"), std::string::npos) << error;
  o = SeedQualityOptions();
  o.drop_y_max = 2;
  EXPECT_FALSE(o.Check(&error));
  EXPECT_NE(error.find("drop_y_max"), std::string::npos) << error;
  o = SeedQualityOptions();
  o.outlier_min_factor = 1.0;
  EXPECT_FALSE(o.Check(&error));
  EXPECT_NE(error.find("outlier_min_factor"), std::string::npos) << error;
  o.outlier_min_factor = 2;
  o.outlier_max_factor = 1.5;
  EXPECT_FALSE(o.Check(&error));
  EXPECT_NE(error.find("outlier_max_factor"), std::string::npos) << error;
  EXPECT_THROW(ApplySeedQuality({}, Camera(), o, 0), std::invalid_argument);
}

}  // namespace
}  // namespace urbanmvs::sensors
