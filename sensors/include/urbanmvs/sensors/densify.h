// Densification of sparse depth samples into a seed map (the paper's treatment of SLAM keypoints):
// each sample seeds the window x window pixels around its nearest pixel centre. Where windows
// overlap, the sample whose position is nearest the pixel wins (ties: the nearer depth), so every
// seeded pixel takes the closest measurement.
#pragma once

#include "urbanmvs/core/camera.h"
#include "urbanmvs/core/maps.h"
#include "urbanmvs/core/seeds.h"

namespace urbanmvs::sensors {

// A seed map of camera.width x camera.height. A sample with a zero normal seeds a fronto-parallel
// patch: the sample's depth on every pixel of its window and the normal (0, 0, -1) (facing the
// camera, constant z-depth). A sample with a normal (camera frame, facing the camera) seeds the
// plane through its 3D point: each window pixel gets the depth where its ray meets the plane (the
// sample's depth where the ray is within 5 degrees of parallel to the plane). Confidence is the
// sample's. Samples outside the image or with a non-finite or non-positive depth are skipped.
// Throws std::invalid_argument unless window is odd and >= 1.
SeedMap DensifySamples(const SparseDepth& samples, const PinholeCamera& camera, int window = 5);

}  // namespace urbanmvs::sensors
