#include <gtest/gtest.h>

#include "urbanmvs/core/error.h"
#include "urbanmvs/sim/synthetic_street.h"

namespace urbanmvs::sim {
namespace {

TEST(SyntheticStreetOptions, DefaultsAreValid) {
  std::string error;
  EXPECT_TRUE(SyntheticStreetOptions().Check(&error)) << error;
  EXPECT_TRUE(RenderOptions().Check(&error)) << error;
  EXPECT_TRUE(LidarModel().Check(&error)) << error;
}

TEST(SyntheticStreetOptions, CheckNamesTheField) {
  std::string error;
  SyntheticStreetOptions o;
  o.supersampling = 0;
  EXPECT_FALSE(o.Check(&error));
  EXPECT_EQ(error, "supersampling: must be >= 1 (is 0)");

  o = SyntheticStreetOptions();
  o.frame_spacing = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(o.Check(&error));
  EXPECT_EQ(error.rfind("frame_spacing: ", 0), 0u) << error;

  o = SyntheticStreetOptions();
  o.lidar_min_elevation = 5;
  EXPECT_FALSE(o.Check(&error));
  EXPECT_EQ(error, "lidar_min_elevation: must be < lidar_max_elevation (is 5)");

  o = SyntheticStreetOptions();
  o.max_building_height = 1;
  EXPECT_FALSE(o.Check(&error));
  EXPECT_EQ(error.rfind("max_building_height: ", 0), 0u) << error;

  o = SyntheticStreetOptions();
  o.keypoint_outlier_fraction = 1.5;
  EXPECT_FALSE(o.Check(&error));
  EXPECT_EQ(error.rfind("keypoint_outlier_fraction: ", 0), 0u) << error;
}

TEST(SyntheticStreetOptions, GenerateRejectsBadOptions) {
  SyntheticStreetOptions o;
  o.num_frames = 0;
  try {
    GenerateStreet(o);
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), "SyntheticStreetOptions");
    EXPECT_EQ(e.problem(), "num_frames: must be in [1, 100000] (is 0)");
  }
}

TEST(StreetRig, CameraKeepsTheFieldOfViewAtOtherSizes) {
  SyntheticStreetOptions o;
  const PinholeCamera full = StreetCamera(o);
  EXPECT_EQ(full.width, 1242);
  EXPECT_DOUBLE_EQ(full.fx, 721.5377);
  EXPECT_DOUBLE_EQ(full.cx, 609.5593);
  o.width = 320;
  o.height = 96;
  const PinholeCamera small = StreetCamera(o);
  EXPECT_EQ(small.width, 320);
  EXPECT_EQ(small.height, 96);
  EXPECT_DOUBLE_EQ(small.fx, small.fy);  // square pixels
  // The left and right image edges (u = -0.5, w - 0.5) see the same rays; the bottom edge (v = h -
  // 0.5) within the 0.7 % difference of the aspect ratios.
  EXPECT_NEAR((-0.5 - small.cx) / small.fx, (-0.5 - full.cx) / full.fx, 1e-12);
  EXPECT_NEAR((319.5 - small.cx) / small.fx, (1241.5 - full.cx) / full.fx, 1e-12);
  EXPECT_NEAR((95.5 - small.cy) / small.fy, (374.5 - full.cy) / full.fy,
              0.007 * (374.5 - full.cy) / full.fy);
  // The size of the reference gives the reference.
  o.width = 1242;
  o.height = 375;
  EXPECT_DOUBLE_EQ(StreetCamera(o).cy, 172.854);
}

TEST(StreetRig, PosesBaselineAndLidarMounting) {
  SyntheticStreetOptions o;
  o.frame_spacing = 1.2;
  const Pose p3 = StreetPose(o, 3);
  EXPECT_TRUE(p3.linear().isIdentity(1e-15));
  EXPECT_NEAR((p3.translation() - Eigen::Vector3d(0, 0, 3.6)).norm(), 0, 1e-12);

  o.lateral_amplitude = 0.5;
  o.yaw_amplitude = 2.0;
  o.motion_period = 8;
  const Pose p2 = StreetPose(o, 2);  // quarter period: full lateral offset, zero yaw
  EXPECT_NEAR(p2.translation().x(), 0.5, 1e-12);
  EXPECT_NEAR(RotationAngle(p2), 0.0, 1e-12);
  const Pose p0 = StreetPose(o, 0);  // full yaw to the right: the optical axis turns towards +x
  EXPECT_NEAR(RotationAngle(p0), 2.0 * M_PI / 180, 1e-12);
  EXPECT_GT((p0.linear() * Eigen::Vector3d::UnitZ()).x(), 0.03);

  EXPECT_NEAR((StreetRightFromLeft(o).translation() - Eigen::Vector3d(0.54, 0, 0)).norm(), 0,
              1e-15);

  const Pose T_cl = StreetCameraFromLidar(o);
  EXPECT_TRUE(IsValidPose(T_cl));
  // LiDAR forward = camera forward, LiDAR up = camera -y, LiDAR left = camera -x.
  EXPECT_NEAR((T_cl.linear() * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitZ()).norm(), 0,
              1e-15);
  EXPECT_NEAR((T_cl.linear() * Eigen::Vector3d::UnitZ() + Eigen::Vector3d::UnitY()).norm(), 0,
              1e-15);
  EXPECT_NEAR((T_cl.linear() * Eigen::Vector3d::UnitY() + Eigen::Vector3d::UnitX()).norm(), 0,
              1e-15);
  // Mounted 0.3 m above (camera -y) and 0.27 m behind (camera -z) the camera.
  EXPECT_NEAR((T_cl.translation() - Eigen::Vector3d(0, -0.3, -0.27)).norm(), 0, 1e-15);
}

}  // namespace
}  // namespace urbanmvs::sim
