#include "urbanmvs/eval/lidar_ground_truth.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "lidar_pixel.h"
#include "urbanmvs/core/error.h"
#include "urbanmvs/core/options.h"

namespace urbanmvs::eval {

bool LidarDepthOptions::Check(std::string* error) const {
  URBANMVS_CHECK_OPTION_GE(min_depth, 0.0);
  URBANMVS_CHECK_OPTION(std::isfinite(max_depth), max_depth, "must be finite");
  URBANMVS_CHECK_OPTION_GT(max_depth, min_depth);
  URBANMVS_CHECK_OPTION_GE(occlusion_window, 1);
  URBANMVS_CHECK_OPTION(occlusion_window % 2 == 1, occlusion_window, "must be odd");
  URBANMVS_CHECK_OPTION_GT(occlusion_ratio, 0.0);
  URBANMVS_CHECK_OPTION_LE(occlusion_ratio, 1.0);
  return true;
}

namespace {

void CheckCameraAndPose(const PinholeCamera& camera, const Pose& T_camera_lidar) {
  if (std::string error; !camera.Check(&error)) throw InputError("camera", error);
  // Only finiteness: extrinsics read from text files are orthonormal to a few digits only.
  if (!T_camera_lidar.matrix().allFinite()) {
    throw InputError("T_camera_lidar", "the LiDAR extrinsic has non-finite entries");
  }
}

}  // namespace

ImageF ProjectLidarDepth(const LidarScan& scan, const Pose& T_camera_lidar,
                         const PinholeCamera& camera, double min_depth, double max_depth,
                         LidarDepthStats* stats) {
  LidarDepthOptions range;
  range.min_depth = min_depth;
  range.max_depth = max_depth;
  if (std::string error; !range.Check(&error)) throw InputError("ProjectLidarDepth", error);
  CheckCameraAndPose(camera, T_camera_lidar);

  LidarDepthStats s;
  s.num_points = scan.points.size();
  ImageF depth(camera.width, camera.height, 1, 0.0f);
  for (const Eigen::Vector4f& point : scan.points) {
    const internal::LidarPixel p = internal::ProjectLidarPoint(point, T_camera_lidar, camera);
    if (!p.finite) {
      ++s.num_invalid;
      continue;
    }
    if (!(p.depth > min_depth && p.depth <= max_depth)) continue;
    ++s.num_in_range;
    if (!p.in_image) continue;
    ++s.num_in_image;
    float& d = depth(p.x, p.y);
    const float z = static_cast<float>(p.depth);
    if (d == 0) {
      ++s.num_pixels;
      d = z;
    } else if (z < d) {
      d = z;
    }
  }
  s.num_gt_pixels = s.num_pixels;
  if (stats != nullptr) *stats = s;
  return depth;
}

ImageF OcclusionFilter(const ImageF& depth, int window, double ratio, size_t* num_removed) {
  LidarDepthOptions o;
  o.occlusion_window = window;
  o.occlusion_ratio = ratio;
  if (std::string error; !o.Check(&error)) throw InputError("OcclusionFilter", error);
  if (depth.channels() != 1) {
    throw InputError("OcclusionFilter", "the depth image must have 1 channel");
  }

  const int w = depth.width(), h = depth.height(), r = window / 2;
  constexpr float kEmpty = std::numeric_limits<float>::infinity();
  auto value = [&](int x, int y) {
    const float d = depth(x, y);
    return std::isfinite(d) && d > 0 ? d : kEmpty;
  };
  // The square min filter is separable: min over rows, then over columns of the row minima.
  ImageF row_min(w, h, 1, kEmpty);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      float m = kEmpty;
      for (int i = std::max(0, x - r); i <= std::min(w - 1, x + r); ++i)
        m = std::min(m, value(i, y));
      row_min(x, y) = m;
    }
  }
  ImageF out(w, h, 1, 0.0f);
  size_t removed = 0;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const float d = value(x, y);
      if (d == kEmpty) continue;
      float m = kEmpty;
      for (int j = std::max(0, y - r); j <= std::min(h - 1, y + r); ++j)
        m = std::min(m, row_min(x, j));
      if (static_cast<double>(m) < ratio * d) {
        ++removed;
      } else {
        out(x, y) = d;
      }
    }
  }
  if (num_removed != nullptr) *num_removed = removed;
  return out;
}

ImageF GroundTruthFromLidar(const LidarScan& scan, const Pose& T_camera_lidar,
                            const PinholeCamera& camera, const LidarDepthOptions& options,
                            LidarDepthStats* stats) {
  if (std::string error; !options.Check(&error)) throw InputError("LidarDepthOptions", error);
  LidarDepthStats s;
  const ImageF projected =
      ProjectLidarDepth(scan, T_camera_lidar, camera, options.min_depth, options.max_depth, &s);
  ImageF gt = OcclusionFilter(projected, options.occlusion_window, options.occlusion_ratio,
                              &s.num_occluded);
  s.num_gt_pixels = s.num_pixels - s.num_occluded;
  if (stats != nullptr) *stats = s;
  return gt;
}

int ScaledOcclusionWindow(double fx) {
  return std::max(3, 2 * static_cast<int>(std::lround(3.0 * fx / 721.5)) + 1);
}

}  // namespace urbanmvs::eval
