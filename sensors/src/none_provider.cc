// "none": no seeds, every pixel starts at random (the unseeded baseline of a seed study).
#include "provider_factories.h"

namespace urbanmvs::sensors {
namespace {

struct NoSeedOptions {
  SeedQualityOptions quality;
};

template <class V>
void VisitFields(NoSeedOptions& o, V& v) {
  v.Section("quality", o.quality);
}

class NoSeedProvider : public SeedProvider {
 public:
  explicit NoSeedProvider(const SeedQualityOptions& quality) : SeedProvider(quality) {}
  std::string name() const override { return "none"; }
  bool GivesSeeds() const override { return false; }
  SparseDepth Samples(const Sequence&, int) const override { return {}; }
  SeedMap Rasterize(const SparseDepth&, const Frame&) const override { return {}; }
};

}  // namespace

std::unique_ptr<SeedProvider> CreateNoSeedProvider(const io::Config& config,
                                                   const std::string& section) {
  NoSeedOptions options;
  config.Read(section, &options);
  return std::make_unique<NoSeedProvider>(options.quality);
}

}  // namespace urbanmvs::sensors
