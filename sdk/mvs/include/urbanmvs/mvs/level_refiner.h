// The hook through which a global refiner runs after each pyramid level of PatchMatch (the paper's
// `Ref` stage). The refine layer implements it; PatchMatch only calls it, so the two layers stay
// independent.
#pragma once

#include <cstdint>

#include "urbanmvs/core/camera.h"
#include "urbanmvs/core/image.h"

namespace urbanmvs::mvs {

// One frame at one level in host memory. The refiner updates depth and normal in place and must
// return them consistent with each other (the normal of the refined surface). Pixels with depth 0
// have no estimate.
struct LevelMaps {
  int frame = 0;
  int level = 0;  // 0 = full resolution
  PinholeCamera camera;
  const ImageU8* image = nullptr;  // grey guide image of the level
  ImageF* depth = nullptr;         // metres
  ImageF* normal = nullptr;        // 3 channels, camera frame
  const ImageF* cost = nullptr;    // PatchMatch cost (1 - NCC) of each pixel's hypothesis
  float min_depth = 0;
  float max_depth = 0;
};

// The same maps on the GPU (CUDA backend): device pointers, row-major width * height.
struct DeviceLevelMaps {
  int frame = 0;
  int level = 0;
  int width = 0, height = 0;
  float fx = 0, fy = 0, cx = 0, cy = 0;
  float* planes = nullptr;  // float4 per pixel: unit normal (camera frame), depth
  const float* costs = nullptr;
  const uint8_t* image = nullptr;  // grey guide image, image_pitch bytes per row
  int image_pitch = 0;
  float min_depth = 0, max_depth = 0;
  void* stream = nullptr;  // cudaStream_t the work must be queued on
};

class LevelRefiner {
 public:
  virtual ~LevelRefiner() = default;
  virtual void Refine(LevelMaps& maps) = 0;
  // Refines on the device and returns true, or returns false if this refiner has no GPU
  // implementation (the backend then downloads the maps, calls Refine() and uploads them).
  virtual bool RefineOnDevice(const DeviceLevelMaps& maps) {
    (void)maps;
    return false;
  }
};

}  // namespace urbanmvs::mvs
