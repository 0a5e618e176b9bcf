#include "urbanmvs/core/pose.h"

#include <cmath>

#include <gtest/gtest.h>

namespace urbanmvs {
namespace {

TEST(Pose, FromRowMajorAndValidation) {
  const double v[12] = {1, 0, 0, 1.5, 0, 1, 0, -2, 0, 0, 1, 3};
  const Pose p = PoseFromRowMajor3x4(v);
  EXPECT_TRUE(IsValidPose(p));
  EXPECT_EQ(p.translation(), Eigen::Vector3d(1.5, -2, 3));
  double bad[12] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, NAN};
  EXPECT_FALSE(IsValidPose(PoseFromRowMajor3x4(bad)));
  const double scaled[12] = {2, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0};
  EXPECT_FALSE(IsValidPose(PoseFromRowMajor3x4(scaled)));
  const double mirror[12] = {-1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0};
  EXPECT_FALSE(IsValidPose(PoseFromRowMajor3x4(mirror)));
}

TEST(Pose, OrthonormalizedIsARotation) {
  Pose p = Pose::Identity();
  p.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY()).toRotationMatrix();
  p.linear()(0, 1) += 1e-4;  // a few digits lost in a text file
  const Pose q = Orthonormalized(p);
  EXPECT_TRUE(IsValidPose(q, 1e-12));
  EXPECT_NEAR(RotationAngle(q), 0.3, 1e-3);
}

}  // namespace
}  // namespace urbanmvs
