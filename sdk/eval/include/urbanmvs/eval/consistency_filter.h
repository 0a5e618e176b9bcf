// The multi-view consistency check of fusion applied to depth maps: a pixel is kept if, in at least
// min_views of its source views, the forward-backward reprojection error is below max_reprojection
// pixels and the depth of the source's point, seen from the reference, differs by less than
// max_relative_depth. This is docs/PROTOCOL.md's "mv-filtered" protocol.
#pragma once

#include <string>
#include <vector>

#include "urbanmvs/core/camera.h"
#include "urbanmvs/core/image.h"
#include "urbanmvs/core/pose.h"

namespace urbanmvs::eval {

struct ConsistencyOptions {
  int min_views = 2;                 // N_min, >= 1
  float max_reprojection = 2.f;      // gamma, pixels, > 0
  float max_relative_depth = 0.01f;  // epsilon, > 0

  bool Check(std::string* error) const;
};

// A view of one frame's depth map with its camera and pose (the map must outlive the view).
struct DepthView {
  const ImageF* depth = nullptr;
  PinholeCamera camera;
  Pose T_world_camera = Pose::Identity();
};

// `ref`'s depth with the inconsistent pixels set to 0; `num_consistent`, if given, counts per pixel
// the consistent views (0..sources.size()).
ImageF FilterConsistentDepth(const DepthView& ref, const std::vector<DepthView>& sources,
                             const ConsistencyOptions& options, ImageU8* num_consistent = nullptr);

}  // namespace urbanmvs::eval
