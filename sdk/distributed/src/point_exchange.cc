#include "urbanmvs/distributed/point_exchange.h"

#include <cstdint>
#include <cstring>
#include <stdexcept>

#include "urbanmvs/core/error.h"
#include "urbanmvs/core/log.h"
#include "urbanmvs/distributed/shard_plan.h"

namespace urbanmvs::distributed {
namespace {

constexpr char kMagic[8] = {'U', 'M', 'V', 'S', 'P', 'T', 'S', '1'};
constexpr size_t kHeaderBytes = sizeof(kMagic) + sizeof(uint64_t) + 1;

template <typename T>
void AppendRaw(const std::vector<T>& values, std::string* out) {
  if (values.empty()) return;
  out->append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
}

}  // namespace

PointRouter::PointRouter(int num_ranks, TileOfPoint tile_of) : tile_of_(std::move(tile_of)) {
  if (num_ranks < 1)
    throw std::invalid_argument(StrCat("PointRouter: num_ranks is ", num_ranks, ", must be >= 1"));
  outgoing_.resize(num_ranks);
}

void PointRouter::Add(const PointCloud& cloud) {
  if (cloud.empty()) return;
  if (!cloud.IsConsistent())
    throw std::invalid_argument("PointRouter::Add: normals/colors do not match the points");
  const int normals = cloud.HasNormals(), colors = cloud.HasColors();
  if (has_normals_ < 0) {
    has_normals_ = normals;
    has_colors_ = colors;
  } else if (normals != has_normals_ || colors != has_colors_) {
    throw std::invalid_argument(
        "PointRouter::Add: clouds with and without normals or colours are mixed");
  }
  const int num_ranks = static_cast<int>(outgoing_.size());
  for (size_t i = 0; i < cloud.size(); ++i) {
    const map::TileId tile = tile_of_(cloud.points[i]);
    PointCloud& out = outgoing_[TileOwner(tile.x, tile.y, num_ranks)];
    out.points.push_back(cloud.points[i]);
    if (normals) out.normals.push_back(cloud.normals[i]);
    if (colors) out.colors.push_back(cloud.colors[i]);
  }
  num_points_ += cloud.size();
}

std::string EncodePoints(const PointCloud& cloud) {
  if (!cloud.IsConsistent())
    throw std::invalid_argument("EncodePoints: normals/colors do not match the points");
  std::string out(kMagic, sizeof(kMagic));
  const uint64_t n = cloud.size();
  out.append(reinterpret_cast<const char*>(&n), sizeof(n));
  const uint8_t flags =
      (cloud.HasNormals() && n > 0 ? 1 : 0) | (cloud.HasColors() && n > 0 ? 2 : 0);
  out.push_back(static_cast<char>(flags));
  out.reserve(out.size() + n * (2 * sizeof(Eigen::Vector3f) + sizeof(Color)));
  AppendRaw(cloud.points, &out);
  if (flags & 1) AppendRaw(cloud.normals, &out);
  if (flags & 2) AppendRaw(cloud.colors, &out);
  return out;
}

PointCloud DecodePoints(const std::string& bytes, const std::string& source) {
  if (bytes.size() < kHeaderBytes) {
    throw InputError(
        source, StrCat("truncated: ", bytes.size(), " bytes, the header alone has ", kHeaderBytes));
  }
  if (std::memcmp(bytes.data(), kMagic, sizeof(kMagic)) != 0)
    throw InputError(source, "not a point block (bad magic)");
  uint64_t n = 0;
  std::memcpy(&n, bytes.data() + sizeof(kMagic), sizeof(n));
  const uint8_t flags = static_cast<uint8_t>(bytes[sizeof(kMagic) + sizeof(n)]);
  if (flags > 3) throw InputError(source, StrCat("unknown flags ", static_cast<int>(flags)));
  const uint64_t per_point = sizeof(Eigen::Vector3f) + ((flags & 1) ? sizeof(Eigen::Vector3f) : 0) +
                             ((flags & 2) ? sizeof(Color) : 0);
  const uint64_t payload = bytes.size() - kHeaderBytes;
  if (n > payload / per_point || n * per_point != payload) {
    throw InputError(source, StrCat("size mismatch: ", n, " points need ", n * per_point,
                                    " bytes after the header, got ", payload));
  }
  PointCloud cloud;
  const char* p = bytes.data() + kHeaderBytes;
  cloud.points.resize(n);
  std::memcpy(static_cast<void*>(cloud.points.data()), p, n * sizeof(Eigen::Vector3f));
  p += n * sizeof(Eigen::Vector3f);
  if (flags & 1) {
    cloud.normals.resize(n);
    std::memcpy(static_cast<void*>(cloud.normals.data()), p, n * sizeof(Eigen::Vector3f));
    p += n * sizeof(Eigen::Vector3f);
  }
  if (flags & 2) {
    cloud.colors.resize(n);
    std::memcpy(static_cast<void*>(cloud.colors.data()), p, n * sizeof(Color));
  }
  for (uint64_t i = 0; i < n; ++i) {
    if (!cloud.points[i].allFinite())
      throw InputError(source, StrCat("point ", i, " is not finite"));
  }
  return cloud;
}

}  // namespace urbanmvs::distributed
