#include "sensor_street.h"

#include <algorithm>
#include <cmath>

namespace urbanmvs::sensors::testing {

sim::SyntheticStreetOptions SensorStreetOptions() {
  sim::SyntheticStreetOptions o;
  o.width = 320;
  o.height = 96;
  o.num_frames = 8;
  o.color = false;
  return o;
}

const sim::SyntheticStreet& SensorStreet() {
  static const sim::SyntheticStreet street = sim::GenerateStreet(SensorStreetOptions());
  return street;
}

RegionError ErrorOnLabel(const ImageF& pred, const ImageF& gt, const ImageU8& labels,
                         sim::Label label) {
  RegionError e;
  double sum = 0;
  for (int y = 0; y < gt.height(); ++y) {
    for (int x = 0; x < gt.width(); ++x) {
      const float g = gt(x, y);
      if (!(g > 0) || labels(x, y) != static_cast<uint8_t>(label)) continue;
      const float p = pred(x, y);
      sum += p > 0 ? std::min(1.0, std::abs(p - g) / static_cast<double>(g)) : 1.0;
      ++e.pixels;
    }
  }
  e.mean_abs_rel = e.pixels > 0 ? sum / e.pixels : 0;
  return e;
}

}  // namespace urbanmvs::sensors::testing
