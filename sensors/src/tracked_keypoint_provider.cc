#include "urbanmvs/sensors/tracked_keypoint_provider.h"

#include <stdexcept>

#include "provider_factories.h"
#include "urbanmvs/core/log.h"
#include "urbanmvs/sensors/keypoint_provider.h"

namespace urbanmvs::sensors {

bool TrackedKeypointSeedOptions::Check(std::string* error) const {
  if (!tracker.Check(error) || !projection.Check(error)) return false;
  if (!quality.Check(error)) {
    if (error != nullptr) *error = "quality." + *error;
    return false;
  }
  return true;
}

namespace {

class TrackedKeypointSeedProvider : public SeedProvider {
 public:
  explicit TrackedKeypointSeedProvider(const TrackedKeypointSeedOptions& options)
      : SeedProvider(options.quality), options_(options) {}

  std::string name() const override { return "tracked_keypoints"; }
  bool NeedsImages() const override { return true; }

  void Prepare(const Sequence& sequence) override {
    KeypointTrackerStats stats;
    WorldKeypoints points = TrackKeypoints(sequence, options_.tracker, &stats);
    LogInfo(StrCat("tracked_keypoints: ", stats.num_points, " points from ", stats.num_tracks,
                   " tracks (", stats.num_short, " too short, ", stats.num_small_angle,
                   " small angle, ", stats.num_reprojection, " reprojection, ", stats.num_depth,
                   " depth, ", stats.num_uncertain, " uncertain depth); mean track ",
                   stats.mean_track_length, " frames, seeding ", stats.mean_seeded_frames));
    KeypointSeedOptions k;
    k.alignment = KeypointAlignmentMode::kExplicit;  // the tracker works in the sequence's world
    k.projection = options_.projection;
    inner_ = MakeKeypointSeedProvider(std::move(points), k, name());
    inner_->Prepare(sequence);
  }

  SparseDepth Samples(const Sequence& sequence, int frame) const override {
    if (!inner_) throw std::logic_error("tracked_keypoints: Prepare() was not called");
    return inner_->Samples(sequence, frame);
  }

  SeedMap Rasterize(const SparseDepth& samples, const Frame& frame) const override {
    if (!inner_) throw std::logic_error("tracked_keypoints: Prepare() was not called");
    return inner_->Rasterize(samples, frame);
  }

 private:
  TrackedKeypointSeedOptions options_;
  std::unique_ptr<SeedProvider> inner_;
};

}  // namespace

std::unique_ptr<SeedProvider> MakeTrackedKeypointSeedProvider(
    const TrackedKeypointSeedOptions& options) {
  if (std::string error; !options.Check(&error)) {
    throw std::invalid_argument("TrackedKeypointSeedOptions: " + error);
  }
  return std::make_unique<TrackedKeypointSeedProvider>(options);
}

std::unique_ptr<SeedProvider> CreateTrackedKeypointSeedProvider(const io::Config& config,
                                                                const std::string& section) {
  TrackedKeypointSeedOptions options;
  config.Read(section, &options);
  return MakeTrackedKeypointSeedProvider(options);
}

}  // namespace urbanmvs::sensors
