// The small synthetic street the command tests run on: 4 grey frames of 160 x 48 in the KITTI
// layout, no right camera. Each test writes its own schedule beside it.
#pragma once

#include <string>

#include "urbanmvs/sim/street_io.h"
#include "urbanmvs/sim/synthetic_street.h"

namespace urbanmvs::testing {

// Writes the street to dir/street and returns that path.
inline std::string WriteTinyStreet(const std::string& dir) {
  sim::SyntheticStreetOptions o;
  o.width = 160;
  o.height = 48;
  o.num_frames = 4;
  o.color = false;
  o.render_right = false;
  const std::string street = dir + "/street";
  sim::WriteStreet(street, sim::GenerateStreet(o));
  return street;
}

}  // namespace urbanmvs::testing
