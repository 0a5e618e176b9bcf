// What a seeded run keeps of its seeds: PatchMatch's result where the images support it, the
// seeds where they do not. The seeds alone (SeedMap::fallback, e.g. their Delaunay interpolation)
// are a good map already; PatchMatch earns a pixel only with a reliable result (seen at the same
// place by enough source views, fusion's multi-view check, and a low enough matching cost) and,
// where a seed plane covers the pixel, only by clearly contradicting it (a pole or a car that the
// sensor's triangle spans). Host code after the last stage, the same for every backend.
#pragma once

#include "urbanmvs/core/maps.h"

namespace urbanmvs::mvs {

struct SeedFallbackParams {
  // A result counts as reliable where its final cost (1 - NCC) is below this and at least
  // min_consistent_views source views agree with its depth; max_cost 0 = never fall back.
  float max_cost = 0.f;
  int min_consistent_views = 0;
  // Inside a seed plane (SeedMap::valid) a reliable result replaces the seed only where their
  // depths differ by more than this fraction of the seed's depth.
  float override_ratio = 0.1f;
};

// Per pixel of `maps` (the size of `seeds`, else unchanged; `consistent_views`, if given, of the
// same size, counts the agreeing source views, mvs's ConsistentViews): keeps PatchMatch's depth
// where it is reliable (and, inside a seed plane, contradicts the seed), else takes the seed plane (depth and
// normal) inside one and the fallback depth outside (PatchMatch's normal kept). Fallback depth 0 =
// no information: the pixel keeps PatchMatch's result. Masked pixels (depth 0) stay 0. Returns the
// number of pixels that took the seeds.
size_t ApplySeedFallback(const SeedMap& seeds, const SeedFallbackParams& params,
                         DepthNormalMaps* maps, const ImageU8* consistent_views = nullptr);

}  // namespace urbanmvs::mvs
