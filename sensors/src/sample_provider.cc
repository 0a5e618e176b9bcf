#include "urbanmvs/sensors/sample_provider.h"

#include <cmath>
#include <stdexcept>
#include <utility>

#include "urbanmvs/core/log.h"

namespace urbanmvs::sensors {
namespace {

class SampleSeedProvider final : public SeedProvider {
 public:
  SampleSeedProvider(std::vector<SparseDepth> samples, const SampleSeedOptions& options)
      : SeedProvider(options.quality), samples_(std::move(samples)), options_(options) {}

  std::string name() const override { return "samples"; }
  SparseDepth Samples(const Sequence&, int frame) const override {
    return frame >= 0 && frame < static_cast<int>(samples_.size()) ? samples_[frame]
                                                                   : SparseDepth();
  }
  SeedMap Rasterize(const SparseDepth& samples, const Frame& frame) const override {
    return TriangulateSamples(samples, frame.camera, options_.triangles);
  }
  bool FallBackToSeeds() const override { return options_.fall_back_to_seeds; }

 private:
  std::vector<SparseDepth> samples_;
  SampleSeedOptions options_;
};

}  // namespace

std::unique_ptr<SeedProvider> MakeSampleSeedProvider(std::vector<SparseDepth> samples,
                                                     const SampleSeedOptions& options) {
  if (std::string error; !options.triangles.Check(&error))
    throw std::invalid_argument("SampleSeedOptions.triangles: " + error);
  for (size_t f = 0; f < samples.size(); ++f) {
    for (size_t k = 0; k < samples[f].size(); ++k) {
      const DepthSample& s = samples[f][k];
      if (!std::isfinite(s.u) || !std::isfinite(s.v) || !std::isfinite(s.depth) || !(s.depth > 0)) {
        throw std::invalid_argument(StrCat("seed samples: frame ", f, ", sample ", k, ": (u ", s.u,
                                           ", v ", s.v, ", depth ", s.depth,
                                           ") is not a finite point with depth > 0"));
      }
    }
  }
  return std::make_unique<SampleSeedProvider>(std::move(samples), options);
}

}  // namespace urbanmvs::sensors
