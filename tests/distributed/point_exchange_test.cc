#include "urbanmvs/distributed/point_exchange.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "urbanmvs/core/error.h"
#include "urbanmvs/distributed/shard_plan.h"

namespace urbanmvs::distributed {
namespace {

// Tiles of 10 m in x and y of the world (the map frame of these tests).
map::TileId TileOf(const Eigen::Vector3f& p) {
  return {static_cast<int>(std::floor(p.x() / 10.f)), static_cast<int>(std::floor(p.y() / 10.f))};
}

PointCloud MakeCloud(int n, bool normals, bool colors) {
  PointCloud c;
  for (int i = 0; i < n; ++i) {
    c.points.emplace_back(-35.f + 1.7f * i, 12.5f - 2.3f * i, 0.25f * i);
    if (normals) c.normals.emplace_back(0.f, 0.f, 1.f);
    if (colors) c.colors.emplace_back(static_cast<uint8_t>(i), 7, static_cast<uint8_t>(255 - i));
  }
  return c;
}

TEST(PointRouterTest, EveryPointGoesToItsTileOwnerInInputOrder) {
  const int ranks = 3;
  PointRouter router(ranks, TileOf);
  const PointCloud a = MakeCloud(40, true, true), b = MakeCloud(25, true, true);
  router.Add(a);
  router.Add(b);
  EXPECT_EQ(router.num_points(), 65u);
  size_t total = 0;
  for (int r = 0; r < ranks; ++r) {
    const PointCloud& out = router.outgoing()[r];
    total += out.size();
    ASSERT_EQ(out.normals.size(), out.size());
    ASSERT_EQ(out.colors.size(), out.size());
    for (const Eigen::Vector3f& p : out.points) {
      const map::TileId t = TileOf(p);
      EXPECT_EQ(TileOwner(t.x, t.y, ranks), r);
    }
  }
  EXPECT_EQ(total, 65u);
  // Order: the points of each destination are those of a, then b, each in input order.
  for (int r = 0; r < ranks; ++r) {
    PointCloud expected;
    for (const PointCloud* c : {&a, &b}) {
      for (size_t i = 0; i < c->size(); ++i) {
        const map::TileId t = TileOf(c->points[i]);
        if (TileOwner(t.x, t.y, ranks) == r) expected.points.push_back(c->points[i]);
      }
    }
    EXPECT_EQ(router.outgoing()[r].points, expected.points) << "rank " << r;
  }
}

TEST(PointRouterTest, RejectsMixedAttributes) {
  PointRouter router(2, TileOf);
  router.Add(MakeCloud(3, true, true));
  EXPECT_THROW(router.Add(MakeCloud(3, false, true)), std::invalid_argument);
  EXPECT_THROW(PointRouter(0, TileOf), std::invalid_argument);
}

TEST(PointWireFormatTest, RoundTripsBitForBit) {
  for (bool normals : {false, true}) {
    for (bool colors : {false, true}) {
      const PointCloud c = MakeCloud(17, normals, colors);
      const PointCloud d = DecodePoints(EncodePoints(c), "test");
      EXPECT_EQ(d.points, c.points);
      EXPECT_EQ(d.normals, c.normals);
      EXPECT_EQ(d.colors, c.colors);
    }
  }
  EXPECT_EQ(DecodePoints(EncodePoints(PointCloud()), "test").size(), 0u);
}

void ExpectDecodeError(const std::string& bytes, const std::string& problem) {
  try {
    DecodePoints(bytes, "points from rank 3");
    FAIL() << "no error for " << problem;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("points from rank 3"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(problem), std::string::npos) << e.what();
  }
}

TEST(PointWireFormatTest, BadBytesNameTheSourceAndTheProblem) {
  const std::string good = EncodePoints(MakeCloud(5, true, true));
  ExpectDecodeError(good.substr(0, 10), "truncated");
  ExpectDecodeError(good.substr(0, good.size() - 1), "size mismatch");
  ExpectDecodeError(good + "x", "size mismatch");
  std::string bad_magic = good;
  bad_magic[0] = 'X';
  ExpectDecodeError(bad_magic, "bad magic");
  PointCloud nan = MakeCloud(2, false, false);
  nan.points[1].y() = std::numeric_limits<float>::quiet_NaN();
  ExpectDecodeError(EncodePoints(nan), "point 1 is not finite");
  std::string bad_flags = EncodePoints(MakeCloud(1, false, false));
  bad_flags[16] = 9;
  ExpectDecodeError(bad_flags, "unknown flags");
}

}  // namespace
}  // namespace urbanmvs::distributed
