// Per-pixel maps of one frame: the state and the output of PatchMatch, the refiner and fusion.
#pragma once

#include <cstdint>

#include "urbanmvs/core/image.h"

namespace urbanmvs {

// Depth/normal hypotheses of one frame and what PatchMatch knows about them.
struct DepthNormalMaps {
  ImageF depth;       // z-depth in metres; 0 = no estimate
  ImageF normal;      // 3 channels, unit normal in the camera frame, facing the camera (n.ray < 0)
  ImageF cost;        // aggregated matching cost, 1 - NCC, in [0, 2]
  ImageF confidence;  // in [0, 1]; refiner input (clip(1 - cost, 0, 1))
  ImageU32
      selected_views;  // bitmask of the source views used by the last evaluation (bit i = source i)

  int width() const { return depth.width(); }
  int height() const { return depth.height(); }
  bool empty() const { return depth.empty(); }
  // Allocates every map at width x height; depth 0, normal (0, 0, -1), cost 2, confidence 0, views
  // 0.
  static DepthNormalMaps Allocate(int width, int height);
};

// Initial hypotheses from a seed provider (the PatchMatch core's entry point). Pixels with valid ==
// 0 are initialized randomly; the others start from depth/normal.
struct SeedMap {
  ImageF depth;       // z-depth in metres
  ImageF normal;      // 3 channels, camera frame, facing the camera
  ImageF confidence;  // in [0, 1]: how much the provider trusts this pixel
  ImageU8 valid;      // 1 = seeded, 0 = not
  // Optional (empty = none): the seeds alone as a depth at every pixel (e.g. their interpolation),
  // 0 where they say nothing. Where PatchMatch's final result is unreliable it takes this depth
  // (PatchMatchOptions::seed_fallback_cost).
  ImageF fallback;

  bool empty() const { return depth.empty(); }
  size_t NumSeeded() const;
  static SeedMap Allocate(int width, int height);
};

}  // namespace urbanmvs
