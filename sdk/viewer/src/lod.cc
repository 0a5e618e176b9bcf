#include "lod.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <tuple>
#include <unordered_map>
#include <vector>

namespace urbanmvs::viewer::internal {
namespace {

struct Cell {
  double weight = 0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  Eigen::Vector3d color = Eigen::Vector3d::Zero();
};

// 21 bits per axis: a grid of 2 million cells along each axis around the origin, far more than
// any tile holds at a voxel of a centimetre or more.
uint64_t Key(int64_t x, int64_t y, int64_t z) {
  constexpr int64_t kBias = int64_t{1} << 20;
  constexpr uint64_t kMask = (uint64_t{1} << 21) - 1;
  return (static_cast<uint64_t>(x + kBias) & kMask) << 42 |
         (static_cast<uint64_t>(y + kBias) & kMask) << 21 |
         (static_cast<uint64_t>(z + kBias) & kMask);
}

template <class T>
void Append(std::string* out, const T* data, size_t bytes) {
  out->append(reinterpret_cast<const char*>(data), bytes);
}

}  // namespace

PointCloud VoxelSubsample(const map::TileCloud& tile, double voxel, double map_voxel) {
  const PointCloud& in = tile.cloud;
  if (!(voxel > map_voxel * (1 + 1e-9))) return in;
  const bool normals = in.HasNormals(), colors = in.HasColors();
  std::unordered_map<uint64_t, Cell> cells;
  cells.reserve(in.size() / 4 + 1);
  for (size_t i = 0; i < in.size(); ++i) {
    const Eigen::Vector3d p = in.points[i].cast<double>();
    const uint64_t key = Key(static_cast<int64_t>(std::floor(p.x() / voxel)),
                             static_cast<int64_t>(std::floor(p.y() / voxel)),
                             static_cast<int64_t>(std::floor(p.z() / voxel)));
    Cell& c = cells[key];
    const double w = i < tile.counts.size() ? std::max<uint32_t>(1, tile.counts[i]) : 1;
    c.weight += w;
    c.position += w * p;
    if (normals) c.normal += w * in.normals[i].cast<double>();
    if (colors) c.color += w * in.colors[i].cast<double>();
  }
  std::vector<std::pair<uint64_t, const Cell*>> order;
  order.reserve(cells.size());
  for (const auto& [key, cell] : cells) order.emplace_back(key, &cell);
  std::sort(order.begin(), order.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  PointCloud out;
  out.points.reserve(order.size());
  for (const auto& [key, c] : order) {
    out.points.push_back((c->position / c->weight).cast<float>());
    if (normals) {
      const double n = c->normal.norm();
      out.normals.push_back(n > 0 ? (c->normal / n).cast<float>().eval() : Eigen::Vector3f::Zero());
    }
    if (colors) {
      const Eigen::Vector3d rgb = (c->color / c->weight).array().round().min(255.0).max(0.0);
      out.colors.push_back(rgb.cast<uint8_t>());
    }
  }
  return out;
}

std::string EncodePoints(const PointCloud& cloud, float voxel) {
  const uint32_t n = static_cast<uint32_t>(cloud.size());
  const uint32_t flags = (cloud.HasColors() ? 1u : 0u) | (cloud.HasNormals() ? 2u : 0u);
  std::string out;
  out.reserve(16 + 18 * static_cast<size_t>(n) + 4);
  out.append("UMVL", 4);
  Append(&out, &n, 4);
  Append(&out, &flags, 4);
  Append(&out, &voxel, 4);
  for (const Eigen::Vector3f& p : cloud.points) Append(&out, p.data(), 12);
  if (cloud.HasColors()) {
    for (const Color& c : cloud.colors) Append(&out, c.data(), 3);
  }
  if (cloud.HasNormals()) {
    for (const Eigen::Vector3f& v : cloud.normals) {
      for (int k = 0; k < 3; ++k) {
        const float q = std::round(std::clamp(v[k], -1.0f, 1.0f) * 127.0f);
        out.push_back(static_cast<char>(static_cast<int8_t>(q)));
      }
    }
  }
  return out;
}

}  // namespace urbanmvs::viewer::internal
