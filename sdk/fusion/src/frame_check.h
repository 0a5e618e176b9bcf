// Validation of a pushed frame: the problems that make its maps unusable, as one sentence.
#pragma once

#include <string>

#include "urbanmvs/core/frame.h"
#include "urbanmvs/core/maps.h"

namespace urbanmvs::fusion::internal {

// "" if the frame and its (non-empty) maps can be fused, else what is wrong, e.g.
// "depth is NaN at pixel (12, 40)".
std::string FindCorruption(const Frame& frame, const DepthNormalMaps& maps);

}  // namespace urbanmvs::fusion::internal
