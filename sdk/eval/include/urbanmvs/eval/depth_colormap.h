// Colour images of depth and error maps, for looking at results (PNG previews, reports). The
// colormap is Turbo (Mikhailov, Google AI Blog 2019, "Turbo, An Improved Rainbow Colormap for
// Visualization"): smooth, with a lightness profile that keeps near and far apart, and readable by
// most colour-blind viewers. Pixels without a value are black, a colour Turbo never reaches (its
// darkest colour is (35, 23, 27)).
#pragma once

#include <array>
#include <cstdint>

#include "urbanmvs/core/image.h"

namespace urbanmvs::eval {

// Turbo at t in [0, 1] (clamped): 0 is dark blue, 0.5 green, 1 dark red. sRGB, 8 bits per channel.
std::array<uint8_t, 3> TurboColor(double t);

// RGB image (3 channels) of a 1-channel depth map: depth min_depth (and nearer) is red (Turbo 1),
// max_depth (and farther) dark blue (Turbo 0), linear in between; pixels without depth (<= 0 or not
// finite) are black. Throws InputError if 0 <= min_depth < max_depth (finite) does not hold or
// depth has more than one channel.
ImageU8 ColorizeDepth(const ImageF& depth, double min_depth, double max_depth);

// RGB image of the relative error |pred - gt| / gt: 0 is dark blue, max_error (and above) dark red;
// black where either map has no depth. Throws InputError if the sizes differ or max_error is not >
// 0.
ImageU8 ColorizeRelativeError(const ImageF& pred, const ImageF& gt, double max_error = 0.2);

}  // namespace urbanmvs::eval
