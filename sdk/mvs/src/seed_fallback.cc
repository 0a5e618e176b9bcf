#include "urbanmvs/mvs/seed_fallback.h"

namespace urbanmvs::mvs {

size_t ApplySeedFallback(const SeedMap& seeds, const SeedFallbackParams& params,
                         DepthNormalMaps* maps, const ImageU8* consistent_views) {
  if (!(params.max_cost > 0.f) || seeds.empty() || seeds.fallback.empty() || maps->empty())
    return 0;
  if (!seeds.fallback.SameShape(maps->width(), maps->height())) return 0;
  if (consistent_views != nullptr && !consistent_views->SameShape(maps->width(), maps->height()))
    consistent_views = nullptr;
  size_t taken = 0;
  for (int y = 0; y < maps->height(); ++y) {
    for (int x = 0; x < maps->width(); ++x) {
      if (!(maps->depth(x, y) > 0.f)) continue;  // masked
      if (seeds.valid(x, y) != 0 && seeds.depth(x, y) > 0.f) {
        maps->depth(x, y) = seeds.depth(x, y);
        for (int c = 0; c < 3; ++c) maps->normal(x, y, c) = seeds.normal(x, y, c);
        ++taken;
        continue;
      }
      // Without counts (no geometric pass) a result that must be verified cannot be.
      const int views = consistent_views != nullptr ? (*consistent_views)(x, y) : 0;
      const bool reliable =
          maps->cost(x, y) < params.max_cost && views >= params.min_consistent_views;
      const float f = seeds.fallback(x, y);
      if (reliable || !(f > 0.f)) continue;
      maps->depth(x, y) = f;
      ++taken;
    }
  }
  return taken;
}

}  // namespace urbanmvs::mvs
