// "tracked_keypoints": the built-in SLAM stand-in (TrackKeypoints) as a seed provider: corners are
// tracked and triangulated over the whole sequence in Prepare(), then projected and densified like
// "keypoints".
#pragma once

#include <memory>

#include "urbanmvs/sensors/keypoint_projection.h"
#include "urbanmvs/sensors/keypoint_tracker.h"
#include "urbanmvs/sensors/seed_provider.h"

namespace urbanmvs::sensors {

struct TrackedKeypointSeedOptions {
  KeypointTrackerOptions tracker;        // section "tracker"
  KeypointProjectionOptions projection;  // flat keys, as in "keypoints"
  SeedQualityOptions quality;

  bool Check(std::string* error) const;
};

template <class V>
void VisitFields(TrackedKeypointSeedOptions& o, V& v) {
  v.Section("tracker", o.tracker);
  VisitFields(o.projection, v);
  v.Section("quality", o.quality);
}

// Throws std::invalid_argument with Check()'s message.
std::unique_ptr<SeedProvider> MakeTrackedKeypointSeedProvider(
    const TrackedKeypointSeedOptions& options);

}  // namespace urbanmvs::sensors
