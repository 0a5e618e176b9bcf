// mvs::ApplySeedFallback: the seed planes stay; between them PatchMatch keeps a pixel only with a
// reliable result (low cost, enough agreeing source views), else the seeds' interpolation.
#include <gtest/gtest.h>

#include "urbanmvs/mvs/seed_fallback.h"

namespace urbanmvs::mvs {
namespace {

struct Scene {
  DepthNormalMaps maps = DepthNormalMaps::Allocate(4, 1);
  SeedMap seeds = SeedMap::Allocate(4, 1);
  Scene() {
    seeds.fallback = ImageF(4, 1, 1, 0.f);
    // Pixels 0, 1: inside a seed plane at 10 m (normal facing up); 2, 3: outside, fallback 20 m.
    for (int x = 0; x < 2; ++x) {
      seeds.depth(x, 0) = 10.f;
      seeds.valid(x, 0) = 1;
      seeds.normal(x, 0, 0) = 0.f;
      seeds.normal(x, 0, 1) = -1.f;
      seeds.normal(x, 0, 2) = 0.f;
      seeds.fallback(x, 0) = 10.f;
    }
    seeds.fallback(2, 0) = seeds.fallback(3, 0) = 20.f;
  }
};

TEST(SeedFallback, OffLeavesTheMapsAlone) {
  Scene s;
  for (int x = 0; x < 4; ++x) s.maps.depth(x, 0) = 3.f;
  EXPECT_EQ(ApplySeedFallback(s.seeds, {0.f, 0}, &s.maps), 0u);
  for (int x = 0; x < 4; ++x) EXPECT_EQ(s.maps.depth(x, 0), 3.f);
  // No fallback in the seeds: nothing to take.
  SeedMap no_fallback = s.seeds;
  no_fallback.fallback = ImageF();
  EXPECT_EQ(ApplySeedFallback(no_fallback, {0.5f, 0}, &s.maps), 0u);
}

TEST(SeedFallback, SeedPlanesStayReliableResultsFillTheGapsTheRestTakesTheInterpolation) {
  Scene s;
  // 0: reliable, 5 m inside the plane -> the plane (10 m, its normal). 1: unreliable -> the plane.
  // 2: reliable, 7 m outside the planes -> kept.  3: unreliable outside -> the fallback (20 m).
  const float depth[4] = {5.f, 50.f, 7.f, 7.f};
  const float cost[4] = {0.1f, 0.9f, 0.1f, 0.9f};
  for (int x = 0; x < 4; ++x) {
    s.maps.depth(x, 0) = depth[x];
    s.maps.cost(x, 0) = cost[x];
  }
  EXPECT_EQ(ApplySeedFallback(s.seeds, {0.5f, 0}, &s.maps), 3u);
  EXPECT_EQ(s.maps.depth(0, 0), 10.f);
  EXPECT_EQ(s.maps.normal(0, 0, 1), -1.f);
  EXPECT_EQ(s.maps.depth(1, 0), 10.f);
  EXPECT_EQ(s.maps.depth(2, 0), 7.f);
  EXPECT_EQ(s.maps.depth(3, 0), 20.f);
}

TEST(SeedFallback, MaskedPixelsAndPixelsWithoutSeedInformationKeepTheirResult) {
  Scene s;
  s.maps.depth(0, 0) = 0.f;  // masked
  s.maps.cost(0, 0) = 2.f;
  s.seeds.fallback(3, 0) = 0.f;  // the seeds say nothing there
  s.maps.depth(3, 0) = 7.f;
  s.maps.cost(3, 0) = 2.f;
  ApplySeedFallback(s.seeds, {0.5f, 0}, &s.maps);
  EXPECT_EQ(s.maps.depth(0, 0), 0.f);
  EXPECT_EQ(s.maps.depth(3, 0), 7.f);
  // Maps of another size are left alone.
  DepthNormalMaps other = DepthNormalMaps::Allocate(5, 1);
  EXPECT_EQ(ApplySeedFallback(s.seeds, {0.5f, 0}, &other), 0u);
}

TEST(SeedFallback, AResultNeedsTheAgreementOfEnoughSourceViews) {
  Scene s;
  for (int x = 2; x < 4; ++x) {
    s.maps.depth(x, 0) = 5.f;
    s.maps.cost(x, 0) = 0.1f;
  }
  ImageU8 views(4, 1, 1, 0);
  views(2, 0) = 1;
  views(3, 0) = 2;  // seen at the same place by two sources
  ApplySeedFallback(s.seeds, {2.f, 2}, &s.maps, &views);
  EXPECT_EQ(s.maps.depth(2, 0), 20.f);
  EXPECT_EQ(s.maps.depth(3, 0), 5.f);
  // Without counts (no geometric pass) a result that needs two views cannot be verified; one that
  // needs none is judged by its cost alone.
  Scene t;
  t.maps.depth(2, 0) = 5.f;
  t.maps.cost(2, 0) = 0.1f;
  ApplySeedFallback(t.seeds, {2.f, 2}, &t.maps);
  EXPECT_EQ(t.maps.depth(2, 0), 20.f);
  t.maps.depth(2, 0) = 5.f;
  ApplySeedFallback(t.seeds, {2.f, 0}, &t.maps);
  EXPECT_EQ(t.maps.depth(2, 0), 5.f);
}

}  // namespace
}  // namespace urbanmvs::mvs
