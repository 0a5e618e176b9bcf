#include "urbanmvs/core/camera.h"

#include <cmath>

#include "urbanmvs/core/options.h"

namespace urbanmvs {

Eigen::Matrix3d PinholeCamera::K() const {
  Eigen::Matrix3d k;
  k << fx, 0, cx, 0, fy, cy, 0, 0, 1;
  return k;
}

Eigen::Matrix3d PinholeCamera::KInverse() const {
  Eigen::Matrix3d k;
  k << 1.0 / fx, 0, -cx / fx, 0, 1.0 / fy, -cy / fy, 0, 0, 1;
  return k;
}

Eigen::Vector2d PinholeCamera::Project(const Eigen::Vector3d& p) const {
  return {fx * p.x() / p.z() + cx, fy * p.y() / p.z() + cy};
}

Eigen::Vector3d PinholeCamera::Unproject(double u, double v, double depth) const {
  return {(u - cx) / fx * depth, (v - cy) / fy * depth, depth};
}

PinholeCamera PinholeCamera::Resized(int new_width, int new_height) const {
  // New pixel i covers old pixels [i*s, (i+1)*s), whose centre is old (i + 0.5) * s - 0.5.
  const double sx = static_cast<double>(width) / new_width;
  const double sy = static_cast<double>(height) / new_height;
  PinholeCamera c = *this;
  c.width = new_width;
  c.height = new_height;
  c.fx = fx / sx;
  c.fy = fy / sy;
  c.cx = (cx + 0.5) / sx - 0.5;
  c.cy = (cy + 0.5) / sy - 0.5;
  return c;
}

bool PinholeCamera::Check(std::string* error) const {
  URBANMVS_CHECK_OPTION_GT(width, 0);
  URBANMVS_CHECK_OPTION_GT(height, 0);
  URBANMVS_CHECK_OPTION(std::isfinite(fx) && fx > 0, fx, "must be finite and > 0");
  URBANMVS_CHECK_OPTION(std::isfinite(fy) && fy > 0, fy, "must be finite and > 0");
  URBANMVS_CHECK_OPTION(std::isfinite(cx), cx, "must be finite");
  URBANMVS_CHECK_OPTION(std::isfinite(cy), cy, "must be finite");
  return true;
}

}  // namespace urbanmvs
