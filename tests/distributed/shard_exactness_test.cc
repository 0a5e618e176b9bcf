// The claim the shard plan rests on: PatchMatch over a shard's computed frames (the halo its
// selected sources need, PlanShards over PatchMatchDependencies) gives its owned frames the same
// maps, bit for bit, as a run over the whole sequence, and a halo one frame shorter does not.
#include <gtest/gtest.h>

#include <cstring>

#include "urbanmvs/distributed/shard_plan.h"
#include "urbanmvs/mvs/patch_match.h"
#include "urbanmvs/refine/graph_refiner.h"
#include "urbanmvs/sim/synthetic_street.h"

namespace urbanmvs::distributed {
namespace {

// The dependency helpers live next to source selection (mvs); the shard plan is built on them.
using mvs::FrameDependency;
using mvs::PatchMatchChain;
using mvs::PatchMatchDependencies;
using mvs::PatchMatchReach;

mvs::PatchMatchOptions SmallSchedule() {
  mvs::PatchMatchOptions o;
  o.num_scales = 2;
  o.num_geom_iterations = 1;
  o.max_source_offset = 3;
  o.num_sources = 2;
  o.num_threads = 2;
  return o;  // bound 3 * (2 * 1 + 1) = 9 frames; the street's sources are i +- 1
}

Sequence Frames(const Sequence& s, int begin, int end) {
  Sequence part;
  part.frames.assign(s.frames.begin() + begin, s.frames.begin() + end);
  // The stereo partners travel with their frames (they are source views too).
  if (s.HasRight())
    part.right_frames.assign(s.right_frames.begin() + begin, s.right_frames.begin() + end);
  return part;
}

std::vector<DepthNormalMaps> RunPatchMatch(const Sequence& frames) {
  mvs::PatchMatch patch_match(SmallSchedule());
  refine::RefinerOptions refine_options;
  refine::GraphRefiner refiner(refine_options);
  patch_match.SetRefiner(&refiner);
  return patch_match.Run(frames);
}

bool SameBits(const ImageF& a, const ImageF& b) {
  return a.SameShape(b) && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

TEST(ShardExactnessTest, OwnedFramesMatchTheWholeRunOnlyWithTheFullHalo) {
  sim::SyntheticStreetOptions street;
  street.width = 96;
  street.height = 48;
  street.num_frames = 8;
  const Sequence sequence = sim::GenerateStreet(street).sequence;
  std::vector<Pose> poses;
  for (const Frame& f : sequence.frames) poses.push_back(f.T_world_camera);
  const std::vector<FrameDependency> deps = PatchMatchDependencies(poses, SmallSchedule());
  ASSERT_EQ(deps[4].sources, (std::vector<int>{3, 5}));
  EXPECT_EQ(deps[4].search_radius, 1);
  EXPECT_EQ(deps[7].sources, (std::vector<int>{6, 5}));  // the end: the search turns inwards
  EXPECT_EQ(deps[7].search_radius, 2);

  // Rank 1 of 2 owns frames 4..7; the bound would compute everything (0..7), the sources need 1..7:
  // two links (4 -> 3 -> 2) and frame 2's sources (1, 3).
  const int chain = PatchMatchChain(SmallSchedule());
  ASSERT_EQ(chain, 2);
  EXPECT_EQ(PlanShards(8, 2, PatchMatchReach(SmallSchedule()))[1].compute_begin, 0);
  const Shard shard = PlanShards(deps, 2, chain)[1];
  ASSERT_EQ(shard.begin, 4);
  ASSERT_EQ(shard.compute_begin, 1);
  ASSERT_EQ(shard.compute_end, 8);

  const std::vector<DepthNormalMaps> whole = RunPatchMatch(sequence);
  const std::vector<DepthNormalMaps> part =
      RunPatchMatch(Frames(sequence, shard.compute_begin, shard.compute_end));
  for (int f = shard.begin; f < shard.end; ++f) {
    const DepthNormalMaps& a = whole[f];
    const DepthNormalMaps& b = part[f - shard.compute_begin];
    ASSERT_FALSE(a.empty());
    EXPECT_TRUE(SameBits(a.depth, b.depth)) << "frame " << f;
    EXPECT_TRUE(SameBits(a.normal, b.normal)) << "frame " << f;
    EXPECT_TRUE(SameBits(a.cost, b.cost)) << "frame " << f;
  }

  // One frame short (computing 2..7): frame 4, at the end of the chain, changes.
  const std::vector<DepthNormalMaps> short_halo =
      RunPatchMatch(Frames(sequence, shard.compute_begin + 1, shard.compute_end));
  EXPECT_FALSE(SameBits(whole[4].depth, short_halo[4 - shard.compute_begin - 1].depth));
}

}  // namespace
}  // namespace urbanmvs::distributed
