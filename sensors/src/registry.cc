// The table of seed providers. A new provider is one file (its Options, class and factory) plus one
// declaration in provider_factories.h and one row here.
#include "provider_factories.h"
#include "urbanmvs/core/error.h"

namespace urbanmvs::sensors {

const std::vector<SeedProviderEntry>& SeedProviders() {
  static const std::vector<SeedProviderEntry> providers = {
      {"none", "no seeds: random initialization everywhere", CreateNoSeedProvider},
      {"keypoints",
       "SLAM/SfM keypoints (COLMAP model, PLY, x y z text, per-image u v depth), 5x5 windows",
       CreateKeypointSeedProvider},
      {"tracked_keypoints",
       "built-in SLAM stand-in: KLT corner tracks triangulated with the known poses",
       CreateTrackedKeypointSeedProvider},
      {"lidar", "LiDAR scan projected with the extrinsic, Delaunay triangles -> planes",
       CreateLidarSeedProvider},
      {"stereo", "the rig's second camera: StereoSGBM with a left-right check",
       CreateStereoSeedProvider},
  };
  return providers;
}

std::string SeedProviderNames() {
  std::string names;
  for (const SeedProviderEntry& e : SeedProviders())
    names += (names.empty() ? "" : ", ") + std::string(e.name);
  return names;
}

std::unique_ptr<SeedProvider> CreateSeedProvider(const std::string& name,
                                                 const io::Config& config) {
  for (const SeedProviderEntry& e : SeedProviders()) {
    if (name == e.name) return e.create(config, "seeds." + name);
  }
  throw InputError(config.source().empty() ? "seed provider" : config.source(),
                   "unknown seed provider '" + name + "' (known: " + SeedProviderNames() + ")");
}

namespace {

struct SeedsSection {
  std::string provider = "none";
};

template <class V>
void VisitFields(SeedsSection& o, V& v) {
  v("provider", o.provider);
}

}  // namespace

std::unique_ptr<SeedProvider> CreateSeedProvider(const io::Config& config) {
  SeedsSection section;
  config.Read("seeds", &section);
  return CreateSeedProvider(section.provider, config);
}

}  // namespace urbanmvs::sensors
