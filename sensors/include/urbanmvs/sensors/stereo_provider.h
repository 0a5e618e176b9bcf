// "stereo": dense depth from the rig's second camera (Sequence::right_frames, ComputeStereoDepth)
// as seeds. Every pixel that passed the left-right check is a sample with its confidence and a
// normal from the local depth gradient (zero where the neighbours disagree by more than 5%); seeds
// are per pixel (window 1) unless the options ask for more.
#pragma once

#include <memory>

#include "urbanmvs/sensors/edge_aware_fill.h"
#include "urbanmvs/sensors/seed_provider.h"
#include "urbanmvs/sensors/stereo_depth.h"

namespace urbanmvs::sensors {

struct StereoSeedOptions {
  StereoOptions stereo;  // flat keys
  int sample_step = 1;   // keep every sample_step-th pixel in x and y as a sample, >= 1
  int window = 1;        // window side each sample seeds, pixels, odd, >= 1
  // PatchMatch's fallback: the matcher's depth, its holes filled along the image's edges
  // (fill.reach_deg 0: the nearest matched pixel, as SeedOnlyDepth).
  EdgeAwareFillOptions fill;  // section "fill"
  SeedQualityOptions quality;

  bool Check(std::string* error) const;
};

template <class V>
void VisitFields(StereoSeedOptions& o, V& v) {
  VisitFields(o.stereo, v);
  v("sample_step", o.sample_step);
  v("window", o.window);
  v.Section("fill", o.fill);
  v.Section("quality", o.quality);
}

// Throws std::invalid_argument with Check()'s message. Prepare() throws InputError(sequence.source,
// ...) without right frames.
std::unique_ptr<SeedProvider> MakeStereoSeedProvider(const StereoSeedOptions& options = {});

}  // namespace urbanmvs::sensors
