// A recorded sequence: what every reader returns and every pipeline stage consumes.
#pragma once

#include <string>
#include <vector>

#include "urbanmvs/core/frame.h"
#include "urbanmvs/core/pose.h"

namespace urbanmvs {

struct Sequence {
  std::string source;        // where it was read from (a path, or "synthetic")
  std::vector<Frame> frames;  // the reference camera (KITTI: camera 2), in time order
  // Optional: the second camera of a stereo rig, one per frame (KITTI: camera 3). Empty if not loaded.
  std::vector<Frame> right_frames;
  // Optional: one LiDAR scan per frame (same order as frames). Empty if not loaded.
  std::vector<LidarScan> scans;
  // Extrinsic of the LiDAR: maps LiDAR points into the reference camera (KITTI: P2 offset * Tr).
  Pose T_camera_lidar = Pose::Identity();
  bool has_lidar_extrinsic = false;

  int size() const { return static_cast<int>(frames.size()); }
  bool HasScans() const { return !scans.empty(); }
  bool HasRight() const { return !right_frames.empty(); }
};

}  // namespace urbanmvs
