// The border-point exchange of a distributed run: each rank sorts the points it fused by the rank
// that owns their tile (TileOwner) and sends every owner its share, as bytes in the format below.
// No MPI here (Communicator::AllToAll moves the bytes).
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "urbanmvs/core/point_cloud.h"
#include "urbanmvs/map/tile_map.h"

namespace urbanmvs::distributed {

class PointRouter {
 public:
  // The map tile of a world-frame point (e.g. TileMap::TileOf of the point in the map frame).
  using TileOfPoint = std::function<map::TileId(const Eigen::Vector3f& point_world)>;

  // Throws std::invalid_argument for num_ranks < 1.
  PointRouter(int num_ranks, TileOfPoint tile_of);

  // Appends every point (with its normal and colour) to the cloud of its tile's owner, in input
  // order, so that an owner inserting the clouds of rank 0, 1, ... in turn adds the points of each
  // voxel in the order a single process would. All clouds must have normals (colours) or none:
  // throws std::invalid_argument otherwise.
  void Add(const PointCloud& cloud);

  // Per destination rank, the points routed to it so far.
  const std::vector<PointCloud>& outgoing() const { return outgoing_; }
  size_t num_points() const { return num_points_; }

 private:
  TileOfPoint tile_of_;
  std::vector<PointCloud> outgoing_;
  size_t num_points_ = 0;
  int has_normals_ = -1, has_colors_ = -1;  // -1 until the first non-empty cloud
};

// The wire format: "UMVSPTS1", point count (uint64), flags (bit 0 normals, bit 1 colours), then
// the points (3 float32 each), normals (3 float32) and colours (3 uint8), native byte order (the
// ranks of one run share a machine type).
std::string EncodePoints(const PointCloud& cloud);
// Throws InputError(source, problem) if the bytes are truncated, too long, of another format, or
// hold a non-finite point.
PointCloud DecodePoints(const std::string& bytes, const std::string& source);

}  // namespace urbanmvs::distributed
