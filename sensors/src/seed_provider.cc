#include "urbanmvs/sensors/seed_provider.h"

#include <cmath>
#include <stdexcept>

#include "urbanmvs/core/log.h"
#include "urbanmvs/sensors/seed_only.h"

namespace urbanmvs::sensors {

SeedProvider::SeedProvider(const SeedQualityOptions& quality) { set_quality(quality); }

void SeedProvider::Prepare(const Sequence&) {}

ImageF SeedProvider::SeedOnlyDepth(const SparseDepth& samples, const Frame& frame) const {
  return InterpolateSamples(samples, frame.camera);
}

ImageF SeedProvider::FallbackDepth(const SeedResult& result, const Frame& frame) const {
  return SeedOnlyDepth(result.samples, frame);
}

void SeedProvider::set_quality(const SeedQualityOptions& quality) {
  if (std::string error; !quality.Check(&error)) {
    throw std::invalid_argument("SeedQualityOptions: " + error);
  }
  quality_ = quality;
}

SeedResult SeedProvider::Compute(const Sequence& sequence, int frame, const Frame* loaded) const {
  if (frame < 0 || frame >= sequence.size()) {
    throw std::invalid_argument(StrCat("SeedProvider::Compute: frame ", frame,
                                       " is not in a sequence of ", sequence.size()));
  }
  const Frame& f = loaded != nullptr ? *loaded : sequence.frames[frame];
  SparseDepth raw = Samples(sequence, frame);
  SeedResult result;
  result.num_raw_samples = raw.size();
  if (f.HasMask()) {
    SparseDepth unmasked;
    unmasked.reserve(raw.size());
    for (const DepthSample& s : raw) {
      const int x = static_cast<int>(std::floor(s.u + 0.5f));
      const int y = static_cast<int>(std::floor(s.v + 0.5f));
      if (f.mask.InBounds(x, y) && f.mask(x, y) == 0) continue;
      unmasked.push_back(s);
    }
    raw.swap(unmasked);
  }
  result.samples =
      quality_.IsIdentity() ? std::move(raw) : ApplySeedQuality(raw, f.camera, quality_, f.index);
  result.map = Rasterize(result.samples, f);
  if (!result.map.empty() && FallBackToSeeds()) result.map.fallback = FallbackDepth(result, f);
  return result;
}

std::function<SeedMap(int, const Frame&)> MakeSeedFunction(
    SeedProvider& provider, const Sequence& sequence,
    std::function<void(int, const SeedResult&)> on_seeds) {
  provider.Prepare(sequence);
  const SeedProvider* p = &provider;
  const Sequence* seq = &sequence;
  return [p, seq, on_seeds](int frame, const Frame& frame_data) {
    if (frame < 0 || frame >= seq->size()) {
      throw std::invalid_argument(StrCat("seed function: frame ", frame,
                                         " is not in the sequence of ", seq->size(),
                                         " frames the provider was prepared with"));
    }
    const PinholeCamera& c = seq->frames[frame].camera;
    if (c.width != frame_data.camera.width || c.height != frame_data.camera.height) {
      throw std::invalid_argument(StrCat(
          "seed function: frame ", frame_data.index, " is ", frame_data.camera.width, "x",
          frame_data.camera.height, " but the provider's sequence has ", c.width, "x", c.height));
    }
    SeedResult result = p->Compute(*seq, frame, &frame_data);
    if (on_seeds) on_seeds(frame, result);
    return std::move(result.map);
  };
}

}  // namespace urbanmvs::sensors
