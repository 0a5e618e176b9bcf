#include "urbanmvs/sensors/triangle_planes.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include <Eigen/Geometry>

#include "triangle_raster.h"
#include "urbanmvs/core/delaunay.h"
#include "urbanmvs/core/options.h"

namespace urbanmvs::sensors {
namespace {

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

}  // namespace

bool TrianglePlaneOptions::Check(std::string* error) const {
  URBANMVS_CHECK_OPTION(max_edge_angle_deg > 0 && max_edge_angle_deg <= 180, max_edge_angle_deg,
                        "must be in (0, 180]");
  URBANMVS_CHECK_OPTION_GT(max_depth_ratio, 1.0);
  URBANMVS_CHECK_OPTION(min_incidence_deg >= 0 && min_incidence_deg < 90, min_incidence_deg,
                        "must be in [0, 90)");
  return true;
}

SeedMap TriangulateSamples(const SparseDepth& samples, const PinholeCamera& camera,
                           const TrianglePlaneOptions& options, TrianglePlaneStats* stats) {
  if (std::string error; !options.Check(&error)) {
    throw std::invalid_argument("TrianglePlaneOptions: " + error);
  }
  const int w = camera.width, h = camera.height;
  SeedMap map = SeedMap::Allocate(w, h);
  TrianglePlaneStats s;

  std::vector<Eigen::Vector2f> pixels;
  std::vector<Eigen::Vector3d> points;  // camera frame
  std::vector<float> confidence;
  for (const DepthSample& d : samples) {
    if (!(std::isfinite(d.depth) && d.depth > 0) || !std::isfinite(d.u) || !std::isfinite(d.v))
      continue;
    if (!camera.InImage(d.u, d.v)) continue;
    pixels.emplace_back(d.u, d.v);
    points.push_back(camera.Unproject(d.u, d.v, d.depth));
    confidence.push_back(d.confidence);
  }
  const auto triangles = DelaunayTriangulation(pixels);
  s.num_triangles = triangles.size();
  const double cos_max_edge = std::cos(options.max_edge_angle_deg * kDegToRad);
  const double sin_min_incidence = std::sin(options.min_incidence_deg * kDegToRad);

  for (const auto& t : triangles) {
    const Eigen::Vector3d& A = points[t[0]];
    const Eigen::Vector3d& B = points[t[1]];
    const Eigen::Vector3d& C = points[t[2]];
    // Edge length as the angle between corner rays.
    const Eigen::Vector3d a = A.normalized(), b = B.normalized(), c = C.normalized();
    if (std::min({a.dot(b), b.dot(c), c.dot(a)}) < cos_max_edge) {
      ++s.num_long_edge;
      continue;
    }
    const double z_min = std::min({A.z(), B.z(), C.z()});
    const double z_max = std::max({A.z(), B.z(), C.z()});
    if (z_max > options.max_depth_ratio * z_min) {
      ++s.num_depth_jump;
      continue;
    }
    Eigen::Vector3d n = (B - A).cross(C - A);
    if (!(n.norm() > 0)) {
      ++s.num_grazing;  // degenerate: the three points are collinear in 3D
      continue;
    }
    n.normalize();
    if (n.dot(A) > 0) n = -n;  // facing the camera
    const Eigen::Vector3d centroid_ray = (A + B + C).normalized();
    if (std::abs(n.dot(centroid_ray)) < sin_min_incidence) {
      ++s.num_grazing;
      continue;
    }
    ++s.num_kept;
    const double nA = n.dot(A);
    const float conf = std::min({confidence[t[0]], confidence[t[1]], confidence[t[2]]});

    // Rasterize: barycentric coordinates of pixel centres in the triangle's image footprint; a
    // pixel on a shared edge goes to the first triangle.
    internal::ForEachPixelInTriangle(pixels[t[0]].cast<double>(), pixels[t[1]].cast<double>(),
                                     pixels[t[2]].cast<double>(), w, h,
                                     [&](int x, int y, double, double, double) {
                                       if (map.valid(x, y)) return;
                                       const Eigen::Vector3d ray = camera.Unproject(x, y, 1.0);
                                       const double z = nA / n.dot(ray);
                                       if (!(z > 0) || !std::isfinite(z)) return;
                                       map.depth(x, y) = static_cast<float>(z);
                                       for (int k = 0; k < 3; ++k)
                                         map.normal(x, y, k) = static_cast<float>(n[k]);
                                       map.confidence(x, y) = conf;
                                       map.valid(x, y) = 1;
                                       ++s.num_seeded_pixels;
                                     });
  }
  if (stats != nullptr) *stats = s;
  return map;
}

}  // namespace urbanmvs::sensors
