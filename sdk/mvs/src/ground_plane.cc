#include "ground_plane.h"

#include <algorithm>

namespace urbanmvs::mvs::internal {

std::vector<hd::Vec3f> GroundNormals(const std::vector<Pose>& poses, double min_travel) {
  const int n = static_cast<int>(poses.size());
  std::vector<hd::Vec3f> normals(n, hd::Vec3f{0.f, -1.f, 0.f});
  for (int i = 0; i < n; ++i) {
    const int before = std::max(0, i - 2), after = std::min(n - 1, i + 2);
    const Eigen::Vector3d travel = poses[i].rotation().transpose() *
                                   (poses[after].translation() - poses[before].translation());
    if (!(travel.norm() >= std::max(min_travel, 1e-3))) continue;
    const Eigen::Vector3d m = travel.normalized();
    Eigen::Vector3d up = -Eigen::Vector3d::UnitY();
    up -= up.dot(m) * m;
    // Travel along the camera's own vertical (not a road vehicle): keep the camera's up axis.
    if (!(up.norm() > 0.5)) continue;
    up.normalize();
    normals[i] = {static_cast<float>(up.x()), static_cast<float>(up.y()),
                  static_cast<float>(up.z())};
  }
  return normals;
}

}  // namespace urbanmvs::mvs::internal
