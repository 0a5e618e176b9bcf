// Seeds the caller already holds (another sensor, a SLAM system, arrays from Python): depth samples
// per frame, rasterized like LiDAR seeds (Delaunay triangle planes).
#pragma once

#include <memory>
#include <vector>

#include "urbanmvs/core/seeds.h"
#include "urbanmvs/sensors/seed_provider.h"
#include "urbanmvs/sensors/triangle_planes.h"

namespace urbanmvs::sensors {

struct SampleSeedOptions {
  TrianglePlaneOptions triangles;
  // Whether PatchMatch's unreliable pixels take the samples' interpolation (SeedMap::fallback):
  // right for a dense, accurate sensor (LiDAR at hundreds of points per frame and more), wrong for
  // a few hundred keypoints, which interpolate worse than PatchMatch matches (docs/BENCHMARKS.md).
  bool fall_back_to_seeds = false;
  SeedQualityOptions quality;
};

// samples[i]: the samples of the sequence's frame i (pixel coordinates of that frame; an empty list
// or a frame beyond the vector = unseeded). Name "samples". Throws std::invalid_argument for bad
// options or a sample that is not finite or has depth <= 0 (naming the frame and the sample).
std::unique_ptr<SeedProvider> MakeSampleSeedProvider(std::vector<SparseDepth> samples,
                                                     const SampleSeedOptions& options = {});

}  // namespace urbanmvs::sensors
