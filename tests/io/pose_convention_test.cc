// The pose conventions of the KITTI readers, checked photometrically: frame k+1 warped into frame k
// through frame k's LiDAR depth and the two poses must match frame k far better than with no warp
// or with the relative pose inverted (a wrong T_a_b / T_b_a, a missing camera offset or a mixed-up
// extrinsic fails).
#include <cmath>
#include <iostream>
#include <string>

#include <gtest/gtest.h>

#include "test_data.h"
#include "urbanmvs/io/kitti_odometry.h"
#include "urbanmvs/io/kitti_raw.h"

namespace urbanmvs::io {
namespace {

constexpr int kRadius = 3;  // 7x7 windows

// Nearest LiDAR depth per pixel of `camera` (0 = none).
ImageF LidarDepth(const LidarScan& scan, const Pose& T_camera_lidar, const PinholeCamera& camera) {
  ImageF depth(camera.width, camera.height, 1, 0.0f);
  for (const Eigen::Vector4f& p : scan.points) {
    const Eigen::Vector3d x = T_camera_lidar * p.head<3>().cast<double>();
    if (x.z() < 1.0 || x.z() > 80.0) continue;
    const Eigen::Vector2d uv = camera.Project(x);
    const int u = static_cast<int>(std::lround(uv.x())), v = static_cast<int>(std::lround(uv.y()));
    if (!depth.InBounds(u, v)) continue;
    float& d = depth(u, v);
    if (d == 0 || x.z() < d) d = static_cast<float>(x.z());
  }
  return depth;
}

float Bilinear(const ImageU8& image, double x, double y) {
  const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
  const double ax = x - x0, ay = y - y0;
  return static_cast<float>((1 - ay) * ((1 - ax) * image(x0, y0) + ax * image(x0 + 1, y0)) +
                            ay * ((1 - ax) * image(x0, y0 + 1) + ax * image(x0 + 1, y0 + 1)));
}

struct NccResult {
  double warp = 0, identity = 0, inverted = 0;
  int pixels = 0;
};

// Mean NCC of 7x7 windows of `ref` around LiDAR pixels against `src` sampled at the pixels that the
// relative pose T_src_ref maps them to (translated windows), for the pose, no motion and the
// inverse pose.
NccResult CompareWarps(const ImageU8& ref, const ImageU8& src, const PinholeCamera& ref_camera,
                       const PinholeCamera& src_camera, const ImageF& depth,
                       const Pose& T_src_ref) {
  const Pose hypotheses[3] = {T_src_ref, Pose::Identity(), T_src_ref.inverse()};
  NccResult result;
  double sums[3] = {0, 0, 0};
  for (int v = kRadius; v < ref.height() - kRadius; ++v) {
    for (int u = kRadius; u < ref.width() - kRadius; ++u) {
      const float d = depth(u, v);
      if (d <= 0) continue;
      double a[49];
      double mean_a = 0;
      int n = 0;
      for (int dy = -kRadius; dy <= kRadius; ++dy) {
        for (int dx = -kRadius; dx <= kRadius; ++dx) mean_a += (a[n++] = ref(u + dx, v + dy));
      }
      mean_a /= n;
      double var_a = 0;
      for (int i = 0; i < n; ++i) var_a += (a[i] - mean_a) * (a[i] - mean_a);
      if (var_a < n * 4.0) continue;  // textureless: NCC is noise
      double ncc[3];
      bool valid = true;
      for (int h = 0; h < 3 && valid; ++h) {
        const Eigen::Vector3d x = hypotheses[h] * ref_camera.Unproject(u, v, d);
        if (x.z() <= 0.1) {
          valid = false;
          break;
        }
        // "No warp" samples the source at the same pixel (the cameras may differ, e.g. a stereo
        // pair).
        const Eigen::Vector2d uv = h == 1 ? Eigen::Vector2d(u, v) : src_camera.Project(x);
        if (uv.x() < kRadius || uv.y() < kRadius || uv.x() >= src.width() - kRadius - 1 ||
            uv.y() >= src.height() - kRadius - 1) {
          valid = false;
          break;
        }
        double b[49];
        double mean_b = 0;
        int m = 0;
        for (int dy = -kRadius; dy <= kRadius; ++dy) {
          for (int dx = -kRadius; dx <= kRadius; ++dx) {
            mean_b += (b[m++] = Bilinear(src, uv.x() + dx, uv.y() + dy));
          }
        }
        mean_b /= m;
        double var_b = 0, cov = 0;
        for (int i = 0; i < m; ++i) {
          var_b += (b[i] - mean_b) * (b[i] - mean_b);
          cov += (a[i] - mean_a) * (b[i] - mean_b);
        }
        ncc[h] = var_b > 1e-6 ? cov / std::sqrt(var_a * var_b) : 0.0;
      }
      if (!valid) continue;
      for (int h = 0; h < 3; ++h) sums[h] += ncc[h];
      ++result.pixels;
    }
  }
  if (result.pixels > 0) {
    result.warp = sums[0] / result.pixels;
    result.identity = sums[1] / result.pixels;
    result.inverted = sums[2] / result.pixels;
  }
  return result;
}

void ExpectWarpWins(const NccResult& r, const std::string& what) {
  std::cout << what << ": mean NCC warp " << r.warp << ", no warp " << r.identity << ", inverted "
            << r.inverted << " over " << r.pixels << " LiDAR pixels\n";
  EXPECT_GT(r.pixels, 2000) << what;
  EXPECT_GT(r.warp, 0.5) << what;
  EXPECT_GT(r.warp, r.identity + 0.1) << what;
  EXPECT_GT(r.warp, r.inverted + 0.1) << what;
}

TEST(PoseConvention, KittiOdometryFrames10To11AndStereo) {
  URBANMVS_REQUIRE_DATA(dir, "kitti_odometry_04");
  KittiOdometryOptions options;
  options.first_frame = 10;
  options.last_frame = 11;
  options.grey = true;
  options.load_scans = true;
  options.load_right = true;
  const Sequence seq = ReadKittiOdometry(dir, options);
  ASSERT_EQ(seq.size(), 2);
  const Frame& ref = seq.frames[0];
  const Frame& next = seq.frames[1];
  const ImageF depth = LidarDepth(seq.scans[0], seq.T_camera_lidar, ref.camera);
  ExpectWarpWins(CompareWarps(ref.image, next.image, ref.camera, next.camera, depth,
                              next.T_world_camera.inverse() * ref.T_world_camera),
                 "odometry 04, frame 11 into 10");
  const Frame& right = seq.right_frames[0];
  ExpectWarpWins(CompareWarps(ref.image, right.image, ref.camera, right.camera, depth,
                              right.T_world_camera.inverse() * ref.T_world_camera),
                 "odometry 04, frame 10 right into left");
}

TEST(PoseConvention, KittiRawFrames0To1AndStereo) {
  URBANMVS_REQUIRE_DATA(
      drive, "kitti_raw_2011_09_26_drive_0009_f0-4/2011_09_26/2011_09_26_drive_0009_sync");
  KittiRawOptions options;
  options.last_frame = 1;
  options.grey = true;
  options.load_scans = true;
  options.load_right = true;
  const Sequence seq = ReadKittiRaw(drive, options);
  ASSERT_EQ(seq.size(), 2);
  const Frame& ref = seq.frames[0];
  const Frame& next = seq.frames[1];
  const ImageF depth = LidarDepth(seq.scans[0], seq.T_camera_lidar, ref.camera);
  ExpectWarpWins(CompareWarps(ref.image, next.image, ref.camera, next.camera, depth,
                              next.T_world_camera.inverse() * ref.T_world_camera),
                 "raw 0009, frame 1 into 0");
  const Frame& right = seq.right_frames[0];
  ExpectWarpWins(CompareWarps(ref.image, right.image, ref.camera, right.camera, depth,
                              right.T_world_camera.inverse() * ref.T_world_camera),
                 "raw 0009, frame 0 right into left");
}

}  // namespace
}  // namespace urbanmvs::io
