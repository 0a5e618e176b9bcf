#include "urbanmvs/distributed/shard_plan.h"

#include <gtest/gtest.h>

#include <set>
#include <stdexcept>
#include <vector>

namespace urbanmvs::distributed {
namespace {

// The dependency helpers live next to source selection (mvs); the shard plan is built on them.
using mvs::ComputeRange;
using mvs::FrameDependency;
using mvs::PatchMatchChain;
using mvs::PatchMatchDependencies;
using mvs::PatchMatchReach;

TEST(PatchMatchReachTest, SourceOffsetTimesTheChainOfGeometricPassesPlusOne) {
  mvs::PatchMatchOptions o;  // the paper's schedule: 3 levels, 2 geometric passes, sources within 6
  EXPECT_EQ(PatchMatchReach(o), 6 * (3 * 2 + 1));
  o.max_source_offset = 1;
  o.num_scales = 2;
  o.num_geom_iterations = 1;
  EXPECT_EQ(PatchMatchReach(o), 3);
  o.num_geom_iterations = 0;  // photometric only: the sources' images and the source selection
  EXPECT_EQ(PatchMatchReach(o), 1);
}

TEST(PlanShardsTest, EveryFrameIsOwnedExactlyOnceInRankOrder) {
  for (int n : {0, 1, 2, 7, 8, 9, 100, 10001}) {
    for (int ranks : {1, 2, 3, 4, 8, 16}) {
      const std::vector<Shard> shards = PlanShards(n, ranks, 5);
      ASSERT_EQ(static_cast<int>(shards.size()), ranks);
      std::vector<int> owners(n, 0);
      int next = 0;
      for (const Shard& s : shards) {
        EXPECT_EQ(s.begin, next) << "n " << n << " ranks " << ranks << " rank " << s.rank;
        next = s.end;
        // Near-equal blocks: sizes differ by at most one frame.
        EXPECT_LE(s.num_owned(), (n + ranks - 1) / ranks);
        EXPECT_GE(s.num_owned(), n / ranks);
        for (int f = s.begin; f < s.end; ++f) owners[f]++;
      }
      EXPECT_EQ(next, n);
      for (int f = 0; f < n; ++f) EXPECT_EQ(owners[f], 1) << "frame " << f;
    }
  }
}

TEST(PlanShardsTest, ComputedFramesCoverTheReachOnBothSides) {
  for (int reach : {0, 1, 3, 42}) {
    const int n = 100;
    for (const Shard& s : PlanShards(n, 4, reach)) {
      EXPECT_EQ(s.compute_begin, std::max(0, s.begin - reach));
      EXPECT_EQ(s.compute_end, std::min(n, s.end + reach));
      // Every frame within `reach` of an owned frame is computed, and nothing farther.
      for (int f = s.begin; f < s.end; ++f) {
        EXPECT_LE(s.compute_begin, std::max(0, f - reach));
        EXPECT_GE(s.compute_end, std::min(n, f + reach + 1));
      }
    }
  }
  // Concrete numbers: 8 frames, 2 ranks, reach 3 (the integration test's schedule).
  const std::vector<Shard> two = PlanShards(8, 2, 3);
  EXPECT_EQ(two[0].begin, 0);
  EXPECT_EQ(two[0].end, 4);
  EXPECT_EQ(two[0].compute_begin, 0);
  EXPECT_EQ(two[0].compute_end, 7);
  EXPECT_EQ(two[1].begin, 4);
  EXPECT_EQ(two[1].end, 8);
  EXPECT_EQ(two[1].compute_begin, 1);
  EXPECT_EQ(two[1].compute_end, 8);
}

TEST(PlanShardsTest, MoreRanksThanFramesLeavesEmptyShards) {
  const std::vector<Shard> shards = PlanShards(3, 5, 2);
  int owned = 0, empty = 0;
  for (const Shard& s : shards) {
    owned += s.num_owned();
    empty += s.empty();
    if (s.empty()) {
      EXPECT_EQ(s.num_computed(), 0);
    }
  }
  EXPECT_EQ(owned, 3);
  EXPECT_EQ(empty, 2);
  EXPECT_EQ(shards[0].num_owned(), 1);  // the first ranks get the frames
  EXPECT_TRUE(shards[4].empty());
  // 10 frames on 4 ranks: 3, 3, 2, 2.
  const std::vector<Shard> four = PlanShards(10, 4, 0);
  EXPECT_EQ(four[0].num_owned(), 3);
  EXPECT_EQ(four[1].num_owned(), 3);
  EXPECT_EQ(four[2].num_owned(), 2);
  EXPECT_EQ(four[3].begin, 8);
}

TEST(PlanShardsTest, RejectsBadArguments) {
  EXPECT_THROW(PlanShards(-1, 2, 0), std::invalid_argument);
  EXPECT_THROW(PlanShards(10, 0, 0), std::invalid_argument);
  EXPECT_THROW(PlanShards(10, 2, -1), std::invalid_argument);
  EXPECT_THROW(TileOwner(0, 0, 0), std::invalid_argument);
}

// A straight drive, 1 m per frame, with the car standing still at frames `stop_begin` ..
// `stop_end` (inclusive).
std::vector<Pose> Drive(int n, int stop_begin = -1, int stop_end = -1) {
  std::vector<Pose> poses;
  double z = 0;
  for (int i = 0; i < n; ++i) {
    if (!(i > stop_begin && i <= stop_end)) z += 1.0;
    Pose p = Pose::Identity();
    p.translation() = Eigen::Vector3d(0, 0, z);
    poses.push_back(p);
  }
  return poses;
}

TEST(PlanShardsFromDependenciesTest, NearestSourcesNeedAThirdOfTheBound) {
  mvs::PatchMatchOptions o;  // K = 4 sources within 6 frames: i +- 1, i +- 2 on a steady drive
  const std::vector<FrameDependency> deps = PatchMatchDependencies(Drive(400), o);
  EXPECT_EQ(deps[100].sources, (std::vector<int>{99, 101, 98, 102}));
  EXPECT_EQ(deps[100].search_radius, 2);
  EXPECT_EQ(deps[0].sources, (std::vector<int>{1, 2, 3, 4}));
  EXPECT_EQ(deps[0].search_radius, 4);
  const std::vector<Shard> tight = PlanShards(deps, 4, PatchMatchChain(o));
  const std::vector<Shard> bound = PlanShards(400, 4, PatchMatchReach(o));
  // 6 links of 2 frames, then the search radius 2 of the last frames: 14 instead of 42.
  for (int r = 1; r < 4; ++r) EXPECT_EQ(tight[r].begin - tight[r].compute_begin, 14) << r;
  for (int r = 0; r < 3; ++r) EXPECT_EQ(tight[r].compute_end - tight[r].end, 14) << r;
  for (int r = 0; r < 4; ++r) {
    EXPECT_EQ(tight[r].begin, bound[r].begin);
    EXPECT_EQ(tight[r].end, bound[r].end);
    EXPECT_GE(tight[r].compute_begin, bound[r].compute_begin);
    EXPECT_LE(tight[r].compute_end, bound[r].compute_end);
  }
  // With one source within one frame the dependencies give exactly the bound.
  o.num_sources = 2;
  o.max_source_offset = 1;
  o.num_scales = 2;
  o.num_geom_iterations = 1;
  const std::vector<Shard> a = PlanShards(PatchMatchDependencies(Drive(50), o), 3, 2);
  const std::vector<Shard> b = PlanShards(50, 3, PatchMatchReach(o));
  for (int r = 0; r < 3; ++r) {
    EXPECT_EQ(a[r].compute_begin, b[r].compute_begin) << r;
    EXPECT_EQ(a[r].compute_end, b[r].compute_end) << r;
  }
}

TEST(PlanShardsFromDependenciesTest, ComputedFramesHoldEveryFrameTheOwnedOnesRead) {
  // A stop makes frames reach farther for sources with a usable baseline.
  mvs::PatchMatchOptions o;
  const int n = 120;
  const std::vector<FrameDependency> deps = PatchMatchDependencies(Drive(n, 55, 60), o);
  EXPECT_GT(deps[58].search_radius, 2);
  const int chain = PatchMatchChain(o);
  for (int ranks : {1, 2, 3, 5, 8}) {
    for (const Shard& s : PlanShards(deps, ranks, chain)) {
      // Brute force: the frames whose maps the owned ones read through `chain` links, then
      // their sources and search windows.
      std::set<int> read;
      for (int f = s.begin; f < s.end; ++f) read.insert(f);
      for (int link = 0; link < chain; ++link) {
        std::set<int> next = read;
        for (int f : read) next.insert(deps[f].sources.begin(), deps[f].sources.end());
        read = next;
      }
      for (int f : read) {
        ASSERT_GE(f, s.compute_begin);
        ASSERT_LT(f, s.compute_end);
        for (int src : deps[f].sources) {
          ASSERT_GE(src, s.compute_begin);
          ASSERT_LT(src, s.compute_end);
        }
        EXPECT_LE(s.compute_begin, std::max(0, f - deps[f].search_radius));
        EXPECT_GE(s.compute_end, std::min(n, f + deps[f].search_radius + 1));
      }
    }
  }
}

TEST(PlanShardsFromDependenciesTest, RejectsBadDependencies) {
  std::vector<FrameDependency> deps(3);
  deps[1].sources = {0, 3};
  EXPECT_THROW(PlanShards(deps, 2, 1), std::invalid_argument);
  deps[1].sources = {0, 2};
  EXPECT_THROW(PlanShards(deps, 2, -1), std::invalid_argument);
  EXPECT_EQ(PlanShards(deps, 2, 1)[0].compute_end, 3);  // frame 1 of rank 0 reads frame 2
}

TEST(TileOwnerTest, TotalDeterministicAndBalanced) {
  for (int ranks : {1, 2, 3, 4, 7, 8}) {
    std::vector<int> load(ranks, 0);
    for (int x = -50; x < 50; ++x) {
      for (int y = -50; y < 50; ++y) {
        const int owner = TileOwner(x, y, ranks);
        ASSERT_GE(owner, 0);
        ASSERT_LT(owner, ranks);
        ASSERT_EQ(owner, TileOwner(x, y, ranks));  // a pure function of the tile
        load[owner]++;
      }
    }
    // 10,000 tiles: every rank within 5% of its share.
    for (int r = 0; r < ranks; ++r)
      EXPECT_NEAR(load[r], 10000.0 / ranks, 500.0 / ranks + 50) << "rank " << r;
  }
  EXPECT_EQ(TileOwner(3, -2, 1), 0);
  // Fixed across builds and machines (the hash is spelled out, not std::hash), so the ranks of a
  // run on different machines agree: golden values.
  EXPECT_EQ(TileOwner(0, 0, 4), 0);
  EXPECT_EQ(TileOwner(1, 0, 4), 3);
  EXPECT_EQ(TileOwner(2, 0, 4), 2);
  EXPECT_EQ(TileOwner(3, 0, 4), 0);
  EXPECT_EQ(TileOwner(-1, 5, 4), 3);
  EXPECT_EQ(TileOwner(123, -77, 7), 6);
  EXPECT_EQ(TileOwner(-3, -3, 2), 0);
}

}  // namespace
}  // namespace urbanmvs::distributed
