// Sparse depth samples: projected LiDAR points, SLAM keypoints, stereo matches.
#pragma once

#include <vector>

#include <Eigen/Core>

namespace urbanmvs {

struct DepthSample {
  float u = 0;                                       // pixel column
  float v = 0;                                       // pixel row
  float depth = 0;                                   // z-depth, metres
  float confidence = 1;                              // in [0, 1]
  Eigen::Vector3f normal = Eigen::Vector3f::Zero();  // camera frame; zero = unknown
};

using SparseDepth = std::vector<DepthSample>;

}  // namespace urbanmvs
