// The multi-view consistency filter keeps a pixel only where enough source views agree on its
// depth.
#include "urbanmvs/eval/consistency_filter.h"

#include <gtest/gtest.h>

namespace urbanmvs::eval {
namespace {

PinholeCamera Camera() {
  PinholeCamera c;
  c.width = 64;
  c.height = 48;
  c.fx = c.fy = 50;
  c.cx = 31.5;
  c.cy = 23.5;
  return c;
}

// Depth of the fronto-parallel plane z = distance seen from a camera at `position` (no rotation).
ImageF PlaneDepth(double distance, const Eigen::Vector3d& position) {
  return ImageF(64, 48, 1, static_cast<float>(distance - position.z()));
}

Pose At(const Eigen::Vector3d& p) {
  Pose T = Pose::Identity();
  T.translation() = p;
  return T;
}

TEST(ConsistencyFilter, KeepsAgreeingPixelsAndDropsTheRest) {
  const PinholeCamera cam = Camera();
  const ImageF ref = PlaneDepth(10, {0, 0, 0});
  const ImageF s1 = PlaneDepth(10, {0.5, 0, 0}), s2 = PlaneDepth(10, {-0.5, 0, 0.5});
  ImageF wrong = PlaneDepth(10.5, {0, 0, 1});  // 5% too far: disagrees
  std::vector<DepthView> sources = {
      {&s1, cam, At({0.5, 0, 0})}, {&s2, cam, At({-0.5, 0, 0.5})}, {&wrong, cam, At({0, 0, 1})}};
  ImageU8 count;
  const ImageF kept =
      FilterConsistentDepth({&ref, cam, At({0, 0, 0})}, sources, ConsistencyOptions(), &count);
  // The centre sees all three views; two agree.
  EXPECT_EQ(count(32, 24), 2);
  EXPECT_FLOAT_EQ(kept(32, 24), 10.f);
  ConsistencyOptions strict;
  strict.min_views = 3;
  const ImageF none = FilterConsistentDepth({&ref, cam, At({0, 0, 0})}, sources, strict);
  EXPECT_EQ(none(32, 24), 0.f);
  // A relative depth error of 0.5% passes epsilon = 1%; 2% does not.
  ImageF near_ok = PlaneDepth(10.05, {0.5, 0, 0}), near_bad = PlaneDepth(10.2, {0.5, 0, 0});
  std::vector<DepthView> one_ok = {{&near_ok, cam, At({0.5, 0, 0})}};
  std::vector<DepthView> one_bad = {{&near_bad, cam, At({0.5, 0, 0})}};
  ConsistencyOptions single;
  single.min_views = 1;
  single.max_reprojection = 10.f;  // only the depth test decides here
  EXPECT_GT(FilterConsistentDepth({&ref, cam, At({0, 0, 0})}, one_ok, single)(32, 24), 0.f);
  EXPECT_EQ(FilterConsistentDepth({&ref, cam, At({0, 0, 0})}, one_bad, single)(32, 24), 0.f);
}

TEST(ConsistencyFilter, RejectsBadOptionsAndMismatchedMaps) {
  const PinholeCamera cam = Camera();
  const ImageF ref = PlaneDepth(10, {0, 0, 0});
  ConsistencyOptions bad;
  bad.min_views = 0;
  std::string error;
  EXPECT_FALSE(bad.Check(&error));
  EXPECT_EQ(error, "min_views: must be >= 1 (is 0)");
  EXPECT_THROW(FilterConsistentDepth({&ref, cam, At({0, 0, 0})}, {}, bad), std::invalid_argument);
  const ImageF small(10, 10, 1, 5.f);
  EXPECT_THROW(FilterConsistentDepth({&ref, cam, At({0, 0, 0})}, {{&small, cam, At({1, 0, 0})}},
                                     ConsistencyOptions()),
               std::invalid_argument);
}

}  // namespace
}  // namespace urbanmvs::eval
