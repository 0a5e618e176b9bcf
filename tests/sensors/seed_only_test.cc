// Seed-only baselines: linear interpolation over the Delaunay triangles, the nearest sample outside
// them, hole filling, and the providers' SeedOnlyDepth as the seed map's fallback.
#include <cmath>

#include <gtest/gtest.h>

#include "urbanmvs/sensors/seed_only.h"
#include "urbanmvs/sensors/seed_provider.h"

namespace urbanmvs::sensors {
namespace {

PinholeCamera Camera(int w = 100, int h = 60) {
  PinholeCamera c;
  c.width = w;
  c.height = h;
  c.fx = c.fy = 80;
  c.cx = w / 2.0 - 0.5;
  c.cy = h / 2.0 - 0.5;
  return c;
}

DepthSample Sample(float u, float v, float depth) {
  DepthSample s;
  s.u = u;
  s.v = v;
  s.depth = depth;
  return s;
}

TEST(SeedOnly, InterpolatesLinearlyInsideTheTrianglesAndTakesTheNearestOutside) {
  const PinholeCamera c = Camera();
  // A depth that is linear in the image inside the square 20..60 x 10..50: reproduced exactly.
  auto depth = [](float u, float v) { return 5.f + 0.1f * u + 0.05f * v; };
  const SparseDepth samples = {Sample(20, 10, depth(20, 10)), Sample(60, 10, depth(60, 10)),
                               Sample(20, 50, depth(20, 50)), Sample(60, 50, depth(60, 50))};
  const ImageF d = InterpolateSamples(samples, c);
  ASSERT_EQ(d.width(), 100);
  ASSERT_EQ(d.height(), 60);
  for (int y = 10; y <= 50; y += 5) {
    for (int x = 20; x <= 60; x += 5) EXPECT_NEAR(d(x, y), depth(x, y), 1e-4) << x << "," << y;
  }
  // Outside the hull: the nearest sample's depth.
  EXPECT_FLOAT_EQ(d(0, 0), depth(20, 10));
  EXPECT_FLOAT_EQ(d(99, 59), depth(60, 50));
  EXPECT_FLOAT_EQ(d(99, 0), depth(60, 10));
  EXPECT_FLOAT_EQ(d(5, 55), depth(20, 50));
}

TEST(SeedOnly, IgnoresBadSamplesAndGivesZeroWithoutAny) {
  const PinholeCamera c = Camera();
  const SparseDepth bad = {Sample(NAN, 3, 4), Sample(3, 3, -1), Sample(500, 3, 4),
                           Sample(3, 3, INFINITY)};
  const ImageF d = InterpolateSamples(bad, c);
  for (int y = 0; y < c.height; ++y)
    for (int x = 0; x < c.width; ++x) ASSERT_EQ(d(x, y), 0.f);
  // One good sample: everywhere its depth.
  SparseDepth one = bad;
  one.push_back(Sample(40, 30, 7.5f));
  const ImageF e = InterpolateSamples(one, c);
  EXPECT_FLOAT_EQ(e(0, 0), 7.5f);
  EXPECT_FLOAT_EQ(e(99, 59), 7.5f);
}

TEST(SeedOnly, FillNearestFillsHolesFromTheNearestValidPixel) {
  ImageF d(10, 4, 1, 0.f);
  d(1, 1) = 3.f;
  d(8, 2) = 9.f;
  const ImageF f = FillNearest(d);
  EXPECT_EQ(f(0, 0), 3.f);
  EXPECT_EQ(f(3, 3), 3.f);
  EXPECT_EQ(f(9, 3), 9.f);
  EXPECT_EQ(f(6, 0), 9.f);
  EXPECT_EQ(f(1, 1), 3.f);
  const ImageF empty = FillNearest(ImageF(5, 5, 1, 0.f));
  EXPECT_EQ(empty(2, 2), 0.f);
}

// A provider whose samples are a fixed list: Compute() fills the map's fallback.
class FixedProvider : public SeedProvider {
 public:
  explicit FixedProvider(SparseDepth s) : SeedProvider({}), samples_(std::move(s)) {}
  std::string name() const override { return "fixed"; }
  SparseDepth Samples(const Sequence&, int) const override { return samples_; }
  SeedMap Rasterize(const SparseDepth& samples, const Frame& frame) const override {
    SeedMap m = SeedMap::Allocate(frame.camera.width, frame.camera.height);
    for (const DepthSample& s : samples) {
      m.depth(static_cast<int>(s.u), static_cast<int>(s.v)) = s.depth;
      m.valid(static_cast<int>(s.u), static_cast<int>(s.v)) = 1;
    }
    return m;
  }

 private:
  SparseDepth samples_;
};

class TrustingProvider : public FixedProvider {
 public:
  using FixedProvider::FixedProvider;
  bool FallBackToSeeds() const override { return true; }
};

TEST(SeedOnly, ComputeGivesTheSeedOnlyDepthAndTheFallbackWhereTheProviderTrustsIt) {
  Sequence seq;
  Frame f;
  f.camera = Camera();
  f.image = ImageU8(100, 60, 1, 128);
  seq.frames.push_back(f);
  FixedProvider p({Sample(10, 10, 4.f), Sample(90, 10, 8.f), Sample(50, 50, 6.f)});
  const SeedResult r = p.Compute(seq, 0);
  const ImageF alone = p.SeedOnlyDepth(r.samples, seq.frames[0]);
  ASSERT_TRUE(alone.SameShape(100, 60));
  EXPECT_FLOAT_EQ(alone(10, 10), 4.f);
  EXPECT_FLOAT_EQ(alone(50, 59), 6.f);  // below the triangle: its nearest sample
  // Inside the triangle: between the corners' depths.
  EXPECT_GT(alone(50, 20), 4.f);
  EXPECT_LT(alone(50, 20), 8.f);
  // A provider that does not trust its seeds alone (the default) gives PatchMatch no fallback.
  EXPECT_TRUE(r.map.fallback.empty());
  TrustingProvider t({Sample(10, 10, 4.f), Sample(90, 10, 8.f), Sample(50, 50, 6.f)});
  const SeedResult rt = t.Compute(seq, 0);
  ASSERT_TRUE(rt.map.fallback.SameShape(100, 60));
  EXPECT_FLOAT_EQ(rt.map.fallback(50, 59), 6.f);
}

TEST(SeedOnly, DenseSensorsFallBackToTheirSeedsKeypointsDoNot) {
  EXPECT_TRUE(CreateSeedProvider("lidar")->FallBackToSeeds());
  EXPECT_TRUE(CreateSeedProvider("stereo")->FallBackToSeeds());
  EXPECT_FALSE(CreateSeedProvider("tracked_keypoints")->FallBackToSeeds());
  EXPECT_FALSE(CreateSeedProvider("none")->FallBackToSeeds());
}

}  // namespace
}  // namespace urbanmvs::sensors
