#include "ground_plane.h"

#include <cmath>

#include <gtest/gtest.h>

namespace urbanmvs::mvs::internal {
namespace {

// A camera pitched down by `pitch` radians (about its x axis), driving along world z on a road
// whose up direction is world -y (the camera convention: y down).
std::vector<Pose> PitchedDrive(int n, double pitch, double spacing) {
  std::vector<Pose> poses;
  for (int i = 0; i < n; ++i) {
    Pose p = Pose::Identity();
    p.linear() = Eigen::AngleAxisd(-pitch, Eigen::Vector3d::UnitX()).toRotationMatrix();
    p.translation() = Eigen::Vector3d(0, 0, spacing * i);
    poses.push_back(p);
  }
  return poses;
}

TEST(GroundPlane, NormalIsTheRoadsUpDirectionInTheCamera) {
  const double pitch = 5.0 * M_PI / 180.0;
  const auto poses = PitchedDrive(6, pitch, 1.0);
  const auto normals = GroundNormals(poses, 0.05);
  ASSERT_EQ(normals.size(), 6u);
  for (int i = 0; i < 6; ++i) {
    const Eigen::Vector3d up_camera = poses[i].rotation().transpose() * -Eigen::Vector3d::UnitY();
    EXPECT_NEAR(normals[i].x, up_camera.x(), 1e-6) << i;
    EXPECT_NEAR(normals[i].y, up_camera.y(), 1e-6) << i;
    EXPECT_NEAR(normals[i].z, up_camera.z(), 1e-6) << i;
    // Not the camera's own up axis: the pitch is removed.
    EXPECT_GT(std::abs(normals[i].z), 0.08) << i;
  }
}

TEST(GroundPlane, StandingStillKeepsTheCamerasUpAxis) {
  const auto normals = GroundNormals(PitchedDrive(4, 0.1, 0.0), 0.05);
  for (const hd::Vec3f& n : normals) {
    EXPECT_FLOAT_EQ(n.x, 0.f);
    EXPECT_FLOAT_EQ(n.y, -1.f);
    EXPECT_FLOAT_EQ(n.z, 0.f);
  }
}

}  // namespace
}  // namespace urbanmvs::mvs::internal
