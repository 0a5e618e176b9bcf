// Small synthetic streets shared by the sim tests (generated once per process).
#pragma once

#include "urbanmvs/core/image.h"
#include "urbanmvs/sim/synthetic_street.h"

namespace urbanmvs::sim::testing {

// 320 x 96 (the KITTI field of view), 10 frames, default everything else.
SyntheticStreetOptions SmallStreetOptions();
const SyntheticStreet& SmallStreet();
// The same street driven with a lateral weave and yaw (non-identity rotations).
const SyntheticStreet& WeavingStreet();

// Grey float image of a frame.
ImageF GreyFloat(const ImageU8& image);
// Bilinear sample of a 1-channel float image at (u, v); false if outside the pixel centres' hull.
bool SampleBilinear(const ImageF& image, double u, double v, float* value);
// Normalized cross-correlation of two equally long sample vectors; 0 if either has no variance.
double Ncc(const std::vector<double>& a, const std::vector<double>& b);

}  // namespace urbanmvs::sim::testing
