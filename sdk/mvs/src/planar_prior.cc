#include "planar_prior.h"

#include <algorithm>
#include <cmath>

#include "urbanmvs/core/delaunay.h"

namespace urbanmvs::mvs::internal {

std::vector<impl::Plane> RasterizePlanarPriors(const std::vector<impl::SupportPoint>& points,
                                               const hd::Intrinsics& K, float min_depth,
                                               float max_depth) {
  std::vector<impl::Plane> priors(static_cast<size_t>(K.width) * K.height,
                                  impl::Plane{0.f, 0.f, -1.f, 0.f});
  if (points.size() < 3) return priors;
  std::vector<Eigen::Vector2f> pixels;
  pixels.reserve(points.size());
  for (const auto& p : points)
    pixels.emplace_back(static_cast<float>(p.x), static_cast<float>(p.y));
  const auto triangles = DelaunayTriangulation(pixels);

  for (const auto& t : triangles) {
    hd::Vec3f X[3];
    float u[3], v[3];
    for (int k = 0; k < 3; ++k) {
      const auto& p = points[t[k]];
      u[k] = static_cast<float>(p.x);
      v[k] = static_cast<float>(p.y);
      X[k] = p.depth * hd::PixelRay(K, u[k], v[k]);
    }
    hd::Vec3f n = hd::Cross(X[1] - X[0], X[2] - X[0]);
    const float len = hd::Norm(n);
    if (!(len > 0.f)) continue;
    n = (1.f / len) * n;
    if (hd::Dot(n, X[0]) > 0.f) n = -n;  // face the camera
    // Plane seen nearly edge-on from the triangle's centre: no usable prior.
    const hd::Vec3f centre = (1.f / 3.f) * (X[0] + X[1] + X[2]);
    if (-hd::Dot(n, hd::Normalized(centre)) < 0.05f) continue;

    const float area = (u[1] - u[0]) * (v[2] - v[0]) - (u[2] - u[0]) * (v[1] - v[0]);
    if (std::abs(area) < 1e-6f) continue;
    const int x0 = std::max(0, static_cast<int>(std::floor(std::min({u[0], u[1], u[2]}))));
    const int x1 = std::min(K.width - 1, static_cast<int>(std::ceil(std::max({u[0], u[1], u[2]}))));
    const int y0 = std::max(0, static_cast<int>(std::floor(std::min({v[0], v[1], v[2]}))));
    const int y1 =
        std::min(K.height - 1, static_cast<int>(std::ceil(std::max({v[0], v[1], v[2]}))));
    const float inv_area = 1.f / area;
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        // Barycentric coordinates of the pixel centre; a small tolerance closes the seams between
        // triangles.
        const float b0 = ((u[1] - x) * (v[2] - y) - (u[2] - x) * (v[1] - y)) * inv_area;
        const float b1 = ((u[2] - x) * (v[0] - y) - (u[0] - x) * (v[2] - y)) * inv_area;
        const float b2 = 1.f - b0 - b1;
        if (b0 < -1e-4f || b1 < -1e-4f || b2 < -1e-4f) continue;
        const hd::Vec3f ray = hd::PixelRay(K, static_cast<float>(x), static_cast<float>(y));
        const float d = impl::PlaneDepthAt(n, 1.f, X[0], ray);
        if (!(d >= min_depth && d <= max_depth)) continue;
        priors[static_cast<size_t>(y) * K.width + x] = impl::MakePlane(n, d);
      }
    }
  }
  return priors;
}

}  // namespace urbanmvs::mvs::internal
