// The ground hypothesis' plane in each frame's camera (PatchMatchOptions::ground_height).
#pragma once

#include <vector>

#include "urbanmvs/core/pose.h"
#include "urbanmvs/hd/math.h"

namespace urbanmvs::mvs::internal {

// Per frame (poses T_world_camera in time order), the unit normal of the road plane in the camera:
// the camera's up axis (-y) made orthogonal to the direction of travel, taken from the frame two
// before to the frame two after (the vehicle drives along the road, so this removes the camera's
// pitch against it). Where the vehicle moved less than `min_travel` metres in that window, the
// camera's up axis itself.
std::vector<hd::Vec3f> GroundNormals(const std::vector<Pose>& poses, double min_travel);

}  // namespace urbanmvs::mvs::internal
