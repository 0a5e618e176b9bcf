// Where a LiDAR point lands in an image: shared by the ground-truth projection and the pixel-aware
// scan split, so both agree on which pixel a point belongs to.
#pragma once

#include <cmath>

#include <Eigen/Core>

#include "urbanmvs/core/camera.h"
#include "urbanmvs/core/pose.h"

namespace urbanmvs::eval::internal {

struct LidarPixel {
  bool finite = false;    // all coordinates finite
  double depth = 0;       // z-depth in the camera frame, metres
  bool in_image = false;  // z > 0 and the nearest pixel centre is inside the image
  int x = -1, y = -1;     // that pixel centre
};

inline LidarPixel ProjectLidarPoint(const Eigen::Vector4f& point, const Pose& T_camera_lidar,
                                    const PinholeCamera& camera) {
  LidarPixel p;
  const Eigen::Vector3d x_lidar = point.head<3>().cast<double>();
  if (!x_lidar.allFinite()) return p;
  p.finite = true;
  const Eigen::Vector3d x_cam = T_camera_lidar * x_lidar;
  p.depth = x_cam.z();
  if (!(p.depth > 0)) return p;
  // Nearest pixel centre: floor(u + 0.5), so that [-0.5, width - 0.5) maps to 0..width-1
  // (PinholeCamera::InImage).
  const double u = std::floor(camera.fx * x_cam.x() / p.depth + camera.cx + 0.5);
  const double v = std::floor(camera.fy * x_cam.y() / p.depth + camera.cy + 0.5);
  if (!(u >= 0 && v >= 0 && u < camera.width && v < camera.height)) return p;
  p.in_image = true;
  p.x = static_cast<int>(u);
  p.y = static_cast<int>(v);
  return p;
}

}  // namespace urbanmvs::eval::internal
