// What a seeded run keeps of its seeds. The seeds alone are a good map already (inside their planes
// a LiDAR scan is accurate to about 2 %), and a PatchMatch result that differs from them is more
// often wrong than right: on KITTI no rule that let PatchMatch overrule a seed plane did better
// than keeping the plane (docs/BENCHMARKS.md). So the seed planes stay, and in the gaps between
// them (depth jumps, sparse regions, where the seeds' interpolation, SeedMap::fallback, is
// weakest) a pixel keeps PatchMatch's depth only where the images support it: a low matching cost
// and the agreement of enough source views (fusion's multi-view check). Host code after the last
// stage, the same for every backend.
#pragma once

#include "urbanmvs/core/maps.h"

namespace urbanmvs::mvs {

struct SeedFallbackParams {
  // A result counts as reliable where its final cost (1 - NCC) is below this and at least
  // min_consistent_views source views agree with its depth; max_cost 0 = never fall back.
  float max_cost = 0.f;
  int min_consistent_views = 0;
};

// Per pixel of `maps` (the size of `seeds`, else unchanged; `consistent_views`, if given, of the
// same size, counts the agreeing source views, mvs's ConsistentViews; without it no result passes
// a min_consistent_views above 0): inside a seed plane (SeedMap::valid) the seed's depth and
// normal; elsewhere PatchMatch's result where it is reliable, else the fallback depth (PatchMatch's
// normal kept). Fallback depth 0 = no information: the pixel keeps PatchMatch's result. Masked
// pixels (depth 0) stay 0. Returns the number of pixels that took the seeds.
size_t ApplySeedFallback(const SeedMap& seeds, const SeedFallbackParams& params,
                         DepthNormalMaps* maps, const ImageU8* consistent_views = nullptr);

}  // namespace urbanmvs::mvs
