// The LiDAR fallback's fill: the gaps between seed planes take the depths they reach without
// crossing an image edge, where the seeds' linear interpolation mixes the near and the far surface.
#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "urbanmvs/sensors/edge_aware_fill.h"
#include "urbanmvs/sensors/seed_only.h"
#include "urbanmvs/sensors/triangle_planes.h"

namespace urbanmvs::sensors {
namespace {

constexpr int kW = 120, kH = 60;
constexpr float kNear = 5.f, kFar = 20.f;

PinholeCamera Camera() {
  PinholeCamera c;
  c.width = kW;
  c.height = kH;
  c.fx = c.fy = 720;  // KITTI's focal length: the default reach is 10 pixels
  c.cx = kW / 2.0 - 0.5;
  c.cy = kH / 2.0 - 0.5;
  return c;
}

// A near pole (dark, x < 60) in front of a far facade (bright), both fronto-parallel; samples on a
// 20-pixel grid, so the triangles between x = 50 and x = 70 span the depth jump.
struct Scene {
  PinholeCamera camera = Camera();
  ImageU8 image{kW, kH, 1, 0};
  SparseDepth samples;
  SeedMap planes;
  ImageF linear;
};

Scene MakeScene() {
  Scene s;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) s.image(x, y) = x < 60 ? 50 : 200;
  for (int y = 5; y < kH; y += 20) {
    for (int x = 10; x < kW; x += 20) {
      DepthSample d;
      d.u = x;
      d.v = y;
      d.depth = x < 60 ? kNear : kFar;
      s.samples.push_back(d);
    }
  }
  s.planes = TriangulateSamples(s.samples, s.camera);
  s.linear = InterpolateSamples(s.samples, s.camera);
  return s;
}

TEST(EdgeAwareFill, KeepsEachSideOfADepthJumpWhereTheInterpolationMixesThem) {
  const Scene s = MakeScene();
  const ImageF fill = EdgeAwareFill(s.planes, s.samples, s.image, s.camera, s.linear);
  ASSERT_TRUE(fill.SameShape(kW, kH));
  int mixed = 0;  // gap pixels where the interpolation is more than 20 % off
  for (int y = 5; y <= 45; ++y) {
    for (int x = 51; x <= 69; ++x) {
      if (s.planes.valid(x, y) != 0) continue;
      const float truth = x < 60 ? kNear : kFar;
      EXPECT_NEAR(fill(x, y), truth, 0.1f * truth) << x << "," << y;
      if (std::fabs(s.linear(x, y) - truth) > 0.2f * truth) ++mixed;
    }
  }
  EXPECT_GT(mixed, 100);
  // The planes stay as they are.
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      if (s.planes.valid(x, y) != 0) {
        ASSERT_EQ(fill(x, y), s.planes.depth(x, y));
      }
    }
  }
}

TEST(EdgeAwareFill, WithoutReachOrImageIsThePlanesAndTheInterpolation) {
  const Scene s = MakeScene();
  EdgeAwareFillOptions off;
  off.reach_deg = 0;
  const ImageF a = EdgeAwareFill(s.planes, s.samples, s.image, s.camera, s.linear, off);
  const ImageF b = EdgeAwareFill(s.planes, s.samples, ImageU8(), s.camera, s.linear);
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      const float expected = s.planes.valid(x, y) != 0 ? s.planes.depth(x, y) : s.linear(x, y);
      ASSERT_EQ(a(x, y), expected);
      ASSERT_EQ(b(x, y), expected);
    }
  }
}

TEST(EdgeAwareFill, RejectsBadOptionsAndSizes) {
  const Scene s = MakeScene();
  for (double reach : {-1.0, 91.0, double(NAN), double(INFINITY)}) {
    EdgeAwareFillOptions o;
    o.reach_deg = reach;
    std::string error;
    EXPECT_FALSE(o.Check(&error));
    EXPECT_NE(error.find("reach_deg"), std::string::npos);
    EXPECT_THROW(EdgeAwareFill(s.planes, s.samples, s.image, s.camera, s.linear, o),
                 std::invalid_argument);
  }
  EdgeAwareFillOptions o;
  o.sigma_color = 0;
  std::string error;
  EXPECT_FALSE(o.Check(&error));
  EXPECT_NE(error.find("sigma_color"), std::string::npos);
  EXPECT_THROW(EdgeAwareFill(s.planes, s.samples, ImageU8(kW / 2, kH, 1, 0), s.camera, s.linear),
               std::invalid_argument);
  EXPECT_THROW(EdgeAwareFill(SeedMap(), s.samples, s.image, s.camera, s.linear),
               std::invalid_argument);
}

}  // namespace
}  // namespace urbanmvs::sensors
