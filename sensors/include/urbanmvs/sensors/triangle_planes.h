// Piecewise-planar seeds from sparse 3D samples (the paper's treatment of LiDAR):
// Delaunay-triangulate the samples' image positions, drop triangles that span a depth discontinuity
// or a gap, and give every pixel inside a kept triangle the plane through the triangle's three 3D
// points (depth and normal).
#pragma once

#include <cstddef>
#include <string>

#include "urbanmvs/core/camera.h"
#include "urbanmvs/core/maps.h"
#include "urbanmvs/core/seeds.h"

namespace urbanmvs::sensors {

struct TrianglePlaneOptions {
  // A triangle is dropped when the rays of two of its corners are more than this far apart,
  // degrees, > 0. An angle rather than pixels, so the same value suits any image resolution. The
  // default bridges the gaps between the rows of a 64-beam LiDAR (~0.4 degrees) and those between a
  // few hundred kept points.
  double max_edge_angle_deg = 6.0;
  // A triangle is dropped when its largest corner depth exceeds its smallest by more than this
  // factor (a depth jump: a pole in front of a facade), > 1. Not tighter: the road far ahead is
  // seen at 1-3 degrees, so a triangle across a few scan rows there spans a ratio of 1.5-2, and a
  // tighter test leaves the far road to the fill (docs/BENCHMARKS.md).
  double max_depth_ratio = 2.0;
  // A triangle is dropped when its plane is seen at a grazing angle below this, degrees (the angle
  // between the plane and the ray through the triangle's centroid), in [0, 90). Depth
  // discontinuities that passed the ratio test look like planes seen edge-on. The road 80 m ahead
  // of a camera 1.65 m up is at 1.2 degrees.
  double min_incidence_deg = 0.5;

  bool Check(std::string* error) const;
};

template <class V>
void VisitFields(TrianglePlaneOptions& o, V& v) {
  v("max_edge_angle_deg", o.max_edge_angle_deg);
  v("max_depth_ratio", o.max_depth_ratio);
  v("min_incidence_deg", o.min_incidence_deg);
}

struct TrianglePlaneStats {
  size_t num_triangles = 0;   // from the Delaunay triangulation
  size_t num_long_edge = 0;   // dropped: an edge longer than max_edge_angle_deg
  size_t num_depth_jump = 0;  // dropped: depth ratio above max_depth_ratio
  size_t num_grazing = 0;     // dropped: incidence below min_incidence_deg
  size_t num_kept = 0;
  size_t num_seeded_pixels = 0;  // pixels inside kept triangles
};

// The seed map of camera.width x camera.height. A pixel (centre at integer coordinates) is inside a
// triangle when its barycentric coordinates are all >= -1e-6 (shared edges go to one of the two
// triangles). Confidence is the smallest of the corners' confidences. Samples outside the image or
// without a finite positive depth are ignored. Throws std::invalid_argument with Check()'s message
// on bad options.
SeedMap TriangulateSamples(const SparseDepth& samples, const PinholeCamera& camera,
                           const TrianglePlaneOptions& options = {},
                           TrianglePlaneStats* stats = nullptr);

}  // namespace urbanmvs::sensors
