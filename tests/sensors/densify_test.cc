// Densification: each sample seeds exactly its window, nearest sample wins, planes follow the
// normal.
#include <cmath>
#include <set>
#include <stdexcept>

#include <gtest/gtest.h>

#include "urbanmvs/sensors/densify.h"

namespace urbanmvs::sensors {
namespace {

PinholeCamera Camera() {
  PinholeCamera c;
  c.width = 64;
  c.height = 40;
  c.fx = c.fy = 50;
  c.cx = 31.5;
  c.cy = 19.5;
  return c;
}

DepthSample Sample(float u, float v, float depth, float confidence = 1) {
  DepthSample s;
  s.u = u;
  s.v = v;
  s.depth = depth;
  s.confidence = confidence;
  return s;
}

TEST(Densify, CoversExactlyTheFiveByFiveWindows) {
  // Isolated samples, one at sub-pixel position (nearest centre (20, 12)), one at the border
  // (clipped).
  const SparseDepth samples = {Sample(10, 10, 5), Sample(20.4f, 11.6f, 8, 0.5f), Sample(0, 39, 12)};
  const SeedMap map = DensifySamples(samples, Camera(), 5);
  std::set<std::pair<int, int>> expected;
  for (const auto& [cx, cy] : std::vector<std::pair<int, int>>{{10, 10}, {20, 12}, {0, 39}}) {
    for (int dy = -2; dy <= 2; ++dy) {
      for (int dx = -2; dx <= 2; ++dx) {
        if (cx + dx >= 0 && cx + dx < 64 && cy + dy >= 0 && cy + dy < 40)
          expected.insert({cx + dx, cy + dy});
      }
    }
  }
  EXPECT_EQ(expected.size(), 25u + 25u + 9u);
  std::set<std::pair<int, int>> seeded;
  for (int y = 0; y < 40; ++y) {
    for (int x = 0; x < 64; ++x) {
      if (map.valid(x, y)) seeded.insert({x, y});
    }
  }
  EXPECT_EQ(seeded, expected);
  EXPECT_EQ(map.NumSeeded(), expected.size());
  // Constant depth (fronto-parallel), normal facing the camera, the sample's confidence.
  for (int y = 10; y <= 14; ++y) {
    for (int x = 18; x <= 22; ++x) {
      EXPECT_EQ(map.depth(x, y), 8.f);
      EXPECT_EQ(map.normal(x, y, 0), 0.f);
      EXPECT_EQ(map.normal(x, y, 1), 0.f);
      EXPECT_EQ(map.normal(x, y, 2), -1.f);
      EXPECT_EQ(map.confidence(x, y), 0.5f);
    }
  }
  EXPECT_EQ(map.depth(0, 39), 12.f);
  EXPECT_EQ(map.depth(12, 12), 5.f);
  EXPECT_EQ(map.depth(13, 10), 0.f);
}

TEST(Densify, WindowOfOneSeedsSinglePixelsAndSevenSeedsFortyNine) {
  const SparseDepth samples = {Sample(30, 20, 4)};
  EXPECT_EQ(DensifySamples(samples, Camera(), 1).NumSeeded(), 1u);
  EXPECT_EQ(DensifySamples(samples, Camera(), 7).NumSeeded(), 49u);
  EXPECT_THROW(DensifySamples(samples, Camera(), 4), std::invalid_argument);
  EXPECT_THROW(DensifySamples(samples, Camera(), 0), std::invalid_argument);
}

TEST(Densify, OverlappingWindowsTakeTheNearestSample) {
  const SparseDepth samples = {Sample(10, 10, 5), Sample(13, 10, 9)};
  const SeedMap map = DensifySamples(samples, Camera(), 5);
  EXPECT_EQ(map.depth(11, 10), 5.f);  // 1 px from the first, 2 px from the second
  EXPECT_EQ(map.depth(12, 10), 9.f);
  EXPECT_EQ(map.depth(8, 10), 5.f);
  EXPECT_EQ(map.depth(15, 10), 9.f);
  EXPECT_EQ(map.NumSeeded(), 25u + 15u);
  // A tie in distance goes to the nearer depth.
  const SeedMap tie = DensifySamples({Sample(10, 10, 5), Sample(12, 10, 3)}, Camera(), 5);
  EXPECT_EQ(tie.depth(11, 10), 3.f);
}

TEST(Densify, SkipsSamplesOutsideTheImageOrWithoutDepth) {
  const SparseDepth samples = {Sample(-3, 10, 5), Sample(10, 10, 0), Sample(10, 10, NAN),
                               Sample(64, 10, 5)};
  EXPECT_EQ(DensifySamples(samples, Camera(), 5).NumSeeded(), 0u);
}

TEST(Densify, ANormalSeedsThePlaneThroughTheSample) {
  const PinholeCamera camera = Camera();
  // A plane tilted about the x axis: the road-like plane y = 1 (camera frame), normal (0, -1, 0).
  const float v = 30;  // below the principal point
  const float depth = static_cast<float>(camera.fy * 1.0 / (v - camera.cy));
  DepthSample s = Sample(20, v, depth);
  s.normal = Eigen::Vector3f(0, -1, 0);
  const SeedMap map = DensifySamples({s}, camera, 5);
  EXPECT_EQ(map.NumSeeded(), 25u);
  for (int y = 28; y <= 32; ++y) {
    const double expected = camera.fy * 1.0 / (y - camera.cy);
    for (int x = 18; x <= 22; ++x) {
      EXPECT_NEAR(map.depth(x, y), expected, 1e-5 * expected);
      EXPECT_EQ(map.normal(x, y, 1), -1.f);
    }
  }
}

}  // namespace
}  // namespace urbanmvs::sensors
