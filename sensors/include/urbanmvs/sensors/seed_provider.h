// Seed providers: whatever sensor gives depth turns it into PatchMatch's initial hypotheses. A
// provider makes the sparse depth samples of a frame (projected keypoints, LiDAR points, stereo
// matches), the seed-quality controls degrade them on request (studies), and the provider turns
// them into a SeedMap at the frame's resolution (densified windows, triangle planes, per pixel).
// PatchMatch perturbs the seeded hypotheses and initializes unseeded pixels at random; a provider
// returns clean seeds.
//
// clang-format off
//   io::Config config = io::Config::Load("run.yaml");     // seeds: { provider: lidar, lidar: {...} }
//   auto provider = sensors::CreateSeedProvider(config);  // by name, options from the config
//   mvs::PatchMatch pm(options);
//   auto maps = pm.Run(sequence, sensors::MakeSeedFunction(*provider, sequence));
// clang-format on
//
// Providers are registered by name in a table (src/registry.cc): "none", "keypoints",
// "tracked_keypoints", "lidar", "stereo". Adding one is one file plus a registration line
// (sensors/README.md).
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "urbanmvs/core/maps.h"
#include "urbanmvs/core/seeds.h"
#include "urbanmvs/core/sequence.h"
#include "urbanmvs/io/config.h"
#include "urbanmvs/sensors/seed_quality.h"

namespace urbanmvs::sensors {

// The seeds of one frame.
struct SeedResult {
  // The sparse samples the map was made from, in the frame's pixel coordinates, after the quality
  // controls (and without samples on masked pixels).
  SparseDepth samples;
  size_t num_raw_samples = 0;  // before the quality controls
  // frame.camera.width x height; empty when the provider has no seeds for the frame (random init).
  // Its `fallback` is FallbackDepth() where the provider trusts its seeds alone
  // (FallBackToSeeds()), else empty.
  SeedMap map;
};

class SeedProvider {
 public:
  virtual ~SeedProvider() = default;
  SeedProvider(const SeedProvider&) = delete;
  SeedProvider& operator=(const SeedProvider&) = delete;

  // The registry name ("lidar", ...).
  virtual std::string name() const = 0;

  // What the provider reads of a dataset beyond the frames' images (a command loads it for it):
  // the LiDAR scans, the stereo partner of every frame. The defaults: neither.
  virtual bool NeedsScans() const { return false; }
  virtual bool NeedsRightCamera() const { return false; }
  // Whether Prepare() or Samples() read the frames' images from the Sequence (tracking, stereo
  // matching): a command then loads every image up front instead of reading them on demand. The
  // default: no (Compute() takes the image and mask from the frame PatchMatch loads).
  virtual bool NeedsImages() const { return false; }
  // False for a provider that never gives a seed ("none"): PatchMatch then runs unseeded.
  virtual bool GivesSeeds() const { return true; }

  // Called once per sequence before any frame: aligns keypoint models with the sequence's world
  // frame, reads per-image files, tracks corners. Throws InputError naming the file or the sequence
  // when the sensor data is missing or bad. The default does nothing.
  virtual void Prepare(const Sequence& sequence);

  // The raw samples of sequence.frames[frame] (frame's pixel coordinates). Thread-safe after
  // Prepare().
  virtual SparseDepth Samples(const Sequence& sequence, int frame) const = 0;

  // The seed map of `samples` for a frame with this camera. Thread-safe.
  virtual SeedMap Rasterize(const SparseDepth& samples, const Frame& frame) const = 0;

  // The seeds alone as a depth at every pixel of `frame`, no image used: the seed-only baseline of
  // the seed study. The default is
  // InterpolateSamples (linear over the samples' Delaunay triangles, nearest sample outside them);
  // dense providers (stereo) fill their holes with the nearest valid pixel instead. Thread-safe.
  virtual ImageF SeedOnlyDepth(const SparseDepth& samples, const Frame& frame) const;
  // Whether PatchMatch's unreliable pixels take FallbackDepth() (SeedMap::fallback, see
  // mvs/seed_fallback.h). True for sensors whose seeds alone make an accurate map (LiDAR, stereo);
  // the default is false: a few hundred keypoints interpolate worse than PatchMatch matches.
  virtual bool FallBackToSeeds() const { return false; }
  // The depth PatchMatch falls back to: the seeds with whatever help the frame's own image gives
  // (LiDAR, stereo: the gaps filled along the image's edges, sensors/edge_aware_fill.h). The
  // default is SeedOnlyDepth(). Thread-safe.
  virtual ImageF FallbackDepth(const SeedResult& result, const Frame& frame) const;

  // Samples -> drop masked pixels -> quality controls -> Rasterize, and FallbackDepth as the map's
  // fallback where FallBackToSeeds() (computed only then). `loaded`, if given, is the frame with
  // its image and mask, for a `sequence` that holds its frames without them (read on demand).
  // Thread-safe after Prepare().
  SeedResult Compute(const Sequence& sequence, int frame, const Frame* loaded = nullptr) const;

  const SeedQualityOptions& quality() const { return quality_; }
  // Throws std::invalid_argument with Check()'s message on bad options.
  void set_quality(const SeedQualityOptions& quality);

 protected:
  explicit SeedProvider(const SeedQualityOptions& quality);

 private:
  SeedQualityOptions quality_;
};

// PatchMatch's seed function (mvs::PatchMatch::SeedFunction) over a provider: calls
// provider.Prepare(sequence) now, then Compute() for each frame PatchMatch loads (with the image
// and mask of the frame it loaded, so `sequence` may hold cameras, poses and scans only unless
// provider.NeedsImages()). `sequence` and
// `provider` must outlive the function. `on_seeds`, if set, sees every frame's result before its
// map goes to PatchMatch (e.g. to count the samples); it may be called from several threads at
// once.
std::function<SeedMap(int frame, const Frame& frame_data)> MakeSeedFunction(
    SeedProvider& provider, const Sequence& sequence,
    std::function<void(int frame, const SeedResult& result)> on_seeds = nullptr);

// ---- Registry
// --------------------------------------------------------------------------------------------

// Creates a provider with its options read from the config section `section` (e.g. "seeds.lidar";
// missing keys keep the defaults). Throws InputError for a bad value in the file and
// std::invalid_argument with the options' Check() message.
using SeedProviderFactory = std::unique_ptr<SeedProvider> (*)(const io::Config& config,
                                                              const std::string& section);

struct SeedProviderEntry {
  const char* name;
  const char* summary;  // one line for --help texts
  SeedProviderFactory create;
};

// Every registered provider, in the order --help texts list them.
const std::vector<SeedProviderEntry>& SeedProviders();
// "none, keypoints, tracked_keypoints, lidar, stereo".
std::string SeedProviderNames();

// The provider `name` with its options from the config section "seeds.<name>". Throws InputError
// naming the config (or "seed provider" when it has none) for an unknown name.
std::unique_ptr<SeedProvider> CreateSeedProvider(const std::string& name,
                                                 const io::Config& config = {});
// The provider named by the config key "seeds.provider" ("none" when absent).
std::unique_ptr<SeedProvider> CreateSeedProvider(const io::Config& config);

}  // namespace urbanmvs::sensors
