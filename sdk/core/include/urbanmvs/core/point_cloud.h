// A point cloud with optional per-point normals and colours (all arrays either empty or of size()).
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace urbanmvs {

using Color = Eigen::Matrix<uint8_t, 3, 1>;

struct PointCloud {
  std::vector<Eigen::Vector3f> points;
  std::vector<Eigen::Vector3f> normals;
  std::vector<Color> colors;

  size_t size() const { return points.size(); }
  bool empty() const { return points.empty(); }
  bool HasNormals() const { return !normals.empty(); }
  bool HasColors() const { return !colors.empty(); }
  // True if normals/colors are either empty or match points in size.
  bool IsConsistent() const {
    return (normals.empty() || normals.size() == points.size()) &&
           (colors.empty() || colors.size() == points.size());
  }
  void Append(const PointCloud& other);
};

}  // namespace urbanmvs
