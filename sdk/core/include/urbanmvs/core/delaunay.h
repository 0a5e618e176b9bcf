// 2D Delaunay triangulation of image points (CGAL underneath), used by the planar priors of
// PatchMatch and by the LiDAR seed provider.
#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>

namespace urbanmvs {

// Triangles as index triples into `points` (counter-clockwise in image coordinates). Duplicate
// points are merged (the first one's index is used); fewer than 3 distinct points give no triangle.
std::vector<std::array<int, 3>> DelaunayTriangulation(const std::vector<Eigen::Vector2f>& points);

}  // namespace urbanmvs
