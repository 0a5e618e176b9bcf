#include "urbanmvs/mvs/source_views.h"

#include <gtest/gtest.h>

namespace urbanmvs::mvs {
namespace {

std::vector<Pose> Straight(int n, double spacing) {
  std::vector<Pose> poses;
  for (int i = 0; i < n; ++i) {
    Pose p = Pose::Identity();
    p.translation() = Eigen::Vector3d(0, 0, spacing * i);
    poses.push_back(p);
  }
  return poses;
}

TEST(SourceViews, TemporalNeighboursShiftAtTheEnds) {
  PatchMatchOptions o;
  const auto s = SelectSourceViews(Straight(10, 1.0), o);
  EXPECT_EQ(s[5].sources, (std::vector<int>{4, 6, 3, 7}));
  EXPECT_EQ(s[0].sources, (std::vector<int>{1, 2, 3, 4}));
  EXPECT_EQ(s[1].sources, (std::vector<int>{0, 2, 3, 4}));
  EXPECT_EQ(s[9].sources, (std::vector<int>{8, 7, 6, 5}));
}

TEST(SourceViews, StoppedCarIsSkippedAndReported) {
  auto poses = Straight(12, 1.0);
  // Frames 5, 6 and 7 recorded while stopped at frame 5's position.
  poses[6].translation() = poses[5].translation();
  poses[7].translation() = poses[5].translation() + Eigen::Vector3d(0, 0, 0.01);
  PatchMatchOptions o;
  const auto s = SelectSourceViews(poses, o);
  EXPECT_EQ(s[6].skipped_stopped, (std::vector<int>{5, 7}));
  EXPECT_EQ(s[6].sources, (std::vector<int>{4, 8, 3, 9}));
  // A sequence that never moves has no usable source at all.
  const auto still = SelectSourceViews(Straight(5, 0.0), o);
  EXPECT_TRUE(still[2].sources.empty());
  EXPECT_EQ(still[2].skipped_stopped.size(), 4u);
}

}  // namespace
}  // namespace urbanmvs::mvs
