#include "urbanmvs/core/maps.h"

#include "urbanmvs/core/point_cloud.h"

namespace urbanmvs {

DepthNormalMaps DepthNormalMaps::Allocate(int width, int height) {
  DepthNormalMaps m;
  m.depth = ImageF(width, height, 1, 0.f);
  m.normal = ImageF(width, height, 3, 0.f);
  for (size_t i = 0; i < m.normal.num_pixels(); ++i) m.normal.data()[3 * i + 2] = -1.f;
  m.cost = ImageF(width, height, 1, 2.f);
  m.confidence = ImageF(width, height, 1, 0.f);
  m.selected_views = ImageU32(width, height, 1, 0u);
  return m;
}

size_t SeedMap::NumSeeded() const {
  size_t n = 0;
  for (uint8_t v : valid.vector()) n += v != 0;
  return n;
}

SeedMap SeedMap::Allocate(int width, int height) {
  SeedMap s;
  s.depth = ImageF(width, height, 1, 0.f);
  s.normal = ImageF(width, height, 3, 0.f);
  s.confidence = ImageF(width, height, 1, 0.f);
  s.valid = ImageU8(width, height, 1, 0);
  return s;
}

void PointCloud::Append(const PointCloud& other) {
  // A cloud that had an attribute keeps it (missing values are zero); an empty cloud takes the
  // other's layout.
  const bool keep_normals = HasNormals() || (empty() && other.HasNormals());
  const bool keep_colors = HasColors() || (empty() && other.HasColors());
  points.insert(points.end(), other.points.begin(), other.points.end());
  if (keep_normals) {
    if (other.HasNormals()) {
      normals.insert(normals.end(), other.normals.begin(), other.normals.end());
    }
    normals.resize(points.size(), Eigen::Vector3f::Zero());
  }
  if (keep_colors) {
    if (other.HasColors()) colors.insert(colors.end(), other.colors.begin(), other.colors.end());
    colors.resize(points.size(), Color::Zero());
  }
}

}  // namespace urbanmvs
