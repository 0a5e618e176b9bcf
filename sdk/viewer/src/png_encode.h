// PNG in memory (libpng), for the images the viewer makes on request: frame images, colourized
// depth and cost maps. io writes PNG files only.
#pragma once

#include <string>

#include "urbanmvs/core/image.h"

namespace urbanmvs::viewer::internal {

// An 8-bit grey (1 channel) or RGB (3 channels) PNG, fast compression (these travel over the
// loopback). Throws std::runtime_error for another channel count or when libpng fails.
std::string EncodePng(const ImageU8& image);

}  // namespace urbanmvs::viewer::internal
