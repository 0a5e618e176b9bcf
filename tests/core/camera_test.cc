#include "urbanmvs/core/camera.h"

#include <gtest/gtest.h>

namespace urbanmvs {
namespace {

PinholeCamera Kitti() {
  PinholeCamera c;
  c.width = 1226;
  c.height = 370;
  c.fx = c.fy = 707.0912;
  c.cx = 601.8873;
  c.cy = 183.1104;
  return c;
}

TEST(PinholeCamera, ProjectUnprojectRoundTrip) {
  const PinholeCamera c = Kitti();
  const Eigen::Vector3d p = c.Unproject(100.25, 300.5, 12.0);
  EXPECT_DOUBLE_EQ(p.z(), 12.0);
  const Eigen::Vector2d uv = c.Project(p);
  EXPECT_NEAR(uv.x(), 100.25, 1e-9);
  EXPECT_NEAR(uv.y(), 300.5, 1e-9);
  EXPECT_TRUE((c.K() * c.KInverse()).isApprox(Eigen::Matrix3d::Identity()));
}

TEST(PinholeCamera, DownsampledKeepsPixelCentres) {
  const PinholeCamera c = Kitti();
  const PinholeCamera h = c.Downsampled();
  EXPECT_EQ(h.width, 613);
  EXPECT_EQ(h.height, 185);
  // Half-res pixel (i, j) is the average of full-res pixels 2i, 2i+1: centre at 2i + 0.5.
  const Eigen::Vector3d p(1.3, -0.4, 9.0);
  const Eigen::Vector2d full = c.Project(p), half = h.Project(p);
  EXPECT_NEAR(2 * half.x() + 0.5, full.x(), 1e-9);
  EXPECT_NEAR(2 * half.y() + 0.5, full.y(), 1e-9);
}

TEST(PinholeCamera, CheckNamesTheField) {
  PinholeCamera c = Kitti();
  std::string error;
  EXPECT_TRUE(c.Check(&error));
  c.fx = std::nan("");
  EXPECT_FALSE(c.Check(&error));
  EXPECT_NE(error.find("fx"), std::string::npos) << error;
  c = Kitti();
  c.width = 0;
  EXPECT_FALSE(c.Check(&error));
  EXPECT_EQ(error, "width: must be > 0 (is 0)");
}

}  // namespace
}  // namespace urbanmvs
