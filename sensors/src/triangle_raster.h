// The pixels of a triangle in the image, shared by the seed planes and the seed interpolation.
#pragma once

#include <algorithm>
#include <cmath>

#include <Eigen/Core>

namespace urbanmvs::sensors::internal {

// Calls visit(x, y, l0, l1, l2) for every pixel centre (x, y) of a width x height image inside the
// triangle p0 p1 p2, with its barycentric coordinates (all >= -1e-6, so shared edges are visited
// by both triangles). A degenerate triangle visits nothing.
template <class Visit>
void ForEachPixelInTriangle(const Eigen::Vector2d& p0, const Eigen::Vector2d& p1,
                            const Eigen::Vector2d& p2, int width, int height, Visit&& visit) {
  const double area = (p1.x() - p0.x()) * (p2.y() - p0.y()) - (p2.x() - p0.x()) * (p1.y() - p0.y());
  if (area == 0) return;
  const int x0 = std::max(0, static_cast<int>(std::ceil(std::min({p0.x(), p1.x(), p2.x()}))));
  const int x1 =
      std::min(width - 1, static_cast<int>(std::floor(std::max({p0.x(), p1.x(), p2.x()}))));
  const int y0 = std::max(0, static_cast<int>(std::ceil(std::min({p0.y(), p1.y(), p2.y()}))));
  const int y1 =
      std::min(height - 1, static_cast<int>(std::floor(std::max({p0.y(), p1.y(), p2.y()}))));
  constexpr double kEps = 1e-6;
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      const double l1 =
          ((x - p0.x()) * (p2.y() - p0.y()) - (p2.x() - p0.x()) * (y - p0.y())) / area;
      const double l2 =
          ((p1.x() - p0.x()) * (y - p0.y()) - (x - p0.x()) * (p1.y() - p0.y())) / area;
      const double l0 = 1.0 - l1 - l2;
      if (l0 < -kEps || l1 < -kEps || l2 < -kEps) continue;
      visit(x, y, l0, l1, l2);
    }
  }
}

}  // namespace urbanmvs::sensors::internal
