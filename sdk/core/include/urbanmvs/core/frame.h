// A frame of a sequence: one camera image with its intrinsics, world pose and optional mask, plus
// the sensor data recorded with it. The world frame is arbitrary but shared by all frames of a
// sequence.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "urbanmvs/core/camera.h"
#include "urbanmvs/core/image.h"
#include "urbanmvs/core/pose.h"

namespace urbanmvs {

// One LiDAR sweep in the sensor's own frame.
struct LidarScan {
  // x, y, z in metres (LiDAR frame), w = reflectance in [0, 1].
  std::vector<Eigen::Vector4f> points;
};

struct Frame {
  int index = 0;         // position in the recording (file number)
  std::string name;      // image file name, e.g. "000042.png"
  double timestamp = 0;  // seconds
  PinholeCamera camera;
  Pose T_world_camera = Pose::Identity();
  ImageU8 image;  // grey (1 channel) or RGB (3 channels)
  // Optional, same size as image; COLMAP's convention: 0 = ignore this pixel (dynamic object, sky),
  // else use.
  ImageU8 mask;

  bool HasMask() const { return !mask.empty(); }
  bool Masked(int x, int y) const { return HasMask() && mask(x, y) == 0; }
};

}  // namespace urbanmvs
