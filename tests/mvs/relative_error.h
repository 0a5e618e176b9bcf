// The per-pixel error of the synthetic-street tests: relative to the exact depth, capped at 1, a
// missing depth counted as 1 (so a hole weighs as much as a gross error).
#pragma once

#include <algorithm>
#include <cmath>

namespace urbanmvs::testing {

inline double CappedRelativeError(float predicted, float truth) {
  return predicted > 0.f ? std::min(1.0, std::abs(double(predicted) - truth) / truth) : 1.0;
}

}  // namespace urbanmvs::testing
