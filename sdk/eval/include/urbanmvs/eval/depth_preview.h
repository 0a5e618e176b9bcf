// PNG previews of depth and error maps (the colours of depth_colormap.h), written through the io
// layer: RGB, 8 bits, replaced atomically. Throws InputError naming the path if it cannot be
// written.
#pragma once

#include <string>

#include "urbanmvs/core/image.h"

namespace urbanmvs::eval {

// ColorizeDepth(depth, min_depth, max_depth) as an RGB PNG: near red, far blue, no depth black.
void WriteDepthPreview(const std::string& path, const ImageF& depth, double min_depth = 1.0,
                       double max_depth = 80.0);

// ColorizeRelativeError(pred, gt, max_error) as an RGB PNG: |pred - gt| / gt from blue (0) to red
// (max_error and above), black where either has no depth.
void WriteErrorPreview(const std::string& path, const ImageF& pred, const ImageF& gt,
                       double max_error = 0.2);

}  // namespace urbanmvs::eval
