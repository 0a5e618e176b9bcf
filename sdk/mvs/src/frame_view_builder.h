// Backend-independent glue: assembling an impl::FrameView from a backend's raw pointers, the
// random-number step of each pass, and the conversion between plane hypotheses and the public
// DepthNormalMaps.
#pragma once

#include <vector>

#include "backend.h"
#include "urbanmvs/hd/conversions.h"

namespace urbanmvs::mvs::internal {

struct SourceParts {
  const uint8_t* image = nullptr;
  int pitch = 0;  // bytes per image row
  const uint8_t* mask = nullptr;
  const float* depth = nullptr;
  unsigned long long texture = 0;  // CUDA texture object over `image` (0 on the CPU)
  const float* values = nullptr;   // `image` as floats, same pitch (the CPU)
};

struct FrameViewParts {
  const uint8_t* ref_image = nullptr;
  int ref_pitch = 0;  // bytes per image row
  unsigned long long ref_texture = 0;
  const uint8_t* ref_mask = nullptr;
  std::vector<SourceParts> sources;  // in task.sources order
  impl::Plane* planes = nullptr;
  float* costs = nullptr;
  uint32_t* views = nullptr;
  const impl::Plane* priors = nullptr;
  const impl::Plane* seeds = nullptr;
};

impl::FrameView BuildFrameView(const LevelTask& task, const FrameViewParts& parts);

// Random-number step of pass (iteration, color); steps 0 and 1 are the initialization's.
inline uint32_t PassStep(int iteration, int color) {
  return 16u + 2u * static_cast<uint32_t>(iteration) + static_cast<uint32_t>(color);
}
// The refinement perturbation shrinks with the iteration: halved each time.
inline float PerturbationScale(int iteration) {
  return 1.f / static_cast<float>(1 << (iteration < 20 ? iteration : 20));
}

using hd::ToCamera;
using hd::ToIntrinsics;
using hd::ToRigid;

// Planes -> output maps: depth (0 where masked or outside [min_depth, max_depth]), normal, cost,
// confidence = clip(1 - cost, 0, 1) (0 without depth), selected views.
DepthNormalMaps ToMaps(const LevelTask& task, const impl::Plane* planes, const float* costs,
                       const uint32_t* views, const uint8_t* mask);
// Output maps -> planes (pixels without depth keep their previous plane).
void FromMaps(const DepthNormalMaps& maps, impl::Plane* planes);

}  // namespace urbanmvs::mvs::internal
