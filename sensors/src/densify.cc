#include "urbanmvs/sensors/densify.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace urbanmvs::sensors {

SeedMap DensifySamples(const SparseDepth& samples, const PinholeCamera& camera, int window) {
  if (window < 1 || window % 2 == 0) {
    throw std::invalid_argument("DensifySamples: window must be odd and >= 1 (is " +
                                std::to_string(window) + ")");
  }
  const int w = camera.width, h = camera.height, r = window / 2;
  SeedMap map = SeedMap::Allocate(w, h);
  ImageF best(w, h, 1, std::numeric_limits<float>::infinity());
  const float sin_min = static_cast<float>(std::sin(5.0 * 3.14159265358979323846 / 180.0));
  for (const DepthSample& s : samples) {
    if (!(std::isfinite(s.depth) && s.depth > 0) || !std::isfinite(s.u) || !std::isfinite(s.v))
      continue;
    if (!camera.InImage(s.u, s.v)) continue;
    const int cx = static_cast<int>(std::floor(s.u + 0.5f));
    const int cy = static_cast<int>(std::floor(s.v + 0.5f));
    const bool planar = s.normal.squaredNorm() > 0.5f;
    const Eigen::Vector3f n = planar ? s.normal.normalized() : Eigen::Vector3f(0, 0, -1);
    const Eigen::Vector3f X = camera.Unproject(s.u, s.v, s.depth).cast<float>();
    const float nX = n.dot(X);
    for (int y = std::max(0, cy - r); y <= std::min(h - 1, cy + r); ++y) {
      for (int x = std::max(0, cx - r); x <= std::min(w - 1, cx + r); ++x) {
        const float d2 = (x - s.u) * (x - s.u) + (y - s.v) * (y - s.v);
        float depth = s.depth;
        if (planar) {
          const Eigen::Vector3f ray = camera.Unproject(x, y, 1.0).cast<float>();
          const float nr = n.dot(ray);
          const float z = nX / nr;
          if (std::abs(nr) > sin_min * ray.norm() && z > 0) depth = z;
        }
        float& b = best(x, y);
        if (d2 < b || (d2 == b && depth < map.depth(x, y))) {
          b = d2;
          map.depth(x, y) = depth;
          for (int c = 0; c < 3; ++c) map.normal(x, y, c) = n[c];
          map.confidence(x, y) = s.confidence;
          map.valid(x, y) = 1;
        }
      }
    }
  }
  return map;
}

}  // namespace urbanmvs::sensors
