// ACMP's planar priors: support points triangulated in the image (Delaunay), a plane through each
// triangle's three back-projected vertices, and every pixel inside a triangle given that plane.
#pragma once

#include <vector>

#include "impl/level_ops_impl.h"

namespace urbanmvs::mvs::internal {

// Per-pixel prior planes (row-major, K.width * K.height; depth 0 = no prior). Triangles whose plane
// is seen edge-on, or whose plane leaves [min_depth, max_depth] at a pixel, give no prior there.
std::vector<impl::Plane> RasterizePlanarPriors(const std::vector<impl::SupportPoint>& points,
                                               const hd::Intrinsics& K, float min_depth,
                                               float max_depth);

}  // namespace urbanmvs::mvs::internal
