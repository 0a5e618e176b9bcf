// A car that drives ahead at the camera's speed (the synthetic street's car_distance) has no
// parallax: temporal stereo matches it best at the far end of the depth range. The floor below the
// ground plane (PatchMatchOptions::ground_floor_tolerance) rules out those underground depths: it
// cuts the error on the car's lower part and, as the car's wrong depth no longer propagates onto
// the road around it, elsewhere.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "relative_error.h"
#include "urbanmvs/mvs/patch_match.h"
#include "urbanmvs/sim/synthetic_street.h"

namespace urbanmvs {
namespace {

// Mean relative error (capped at 1, a missing depth counts 1) over the inner frames' pixels with
// (car = true) or without (false) the car's label.
double AbsRel(const std::vector<DepthNormalMaps>& maps, const sim::SyntheticStreet& street,
              bool car) {
  double sum = 0;
  size_t n = 0;
  for (int f = 1; f + 1 < street.sequence.size(); ++f) {
    const ImageF& gt = street.depth[f];
    for (int y = 0; y < gt.height(); ++y) {
      for (int x = 0; x < gt.width(); ++x) {
        const float g = gt(x, y), p = maps[f].depth(x, y);
        const bool on_car = street.labels[f](x, y) == static_cast<uint8_t>(sim::Label::kCar);
        if (!(g > 0.f) || on_car != car) continue;
        sum += testing::CappedRelativeError(p, g);
        ++n;
      }
    }
  }
  return n ? sum / n : 0.0;
}

TEST(PatchMatchMovingCar, TheFloorKeepsTheCarAboveTheRoad) {
  sim::SyntheticStreetOptions so;
  so.width = 320;
  so.height = 96;
  so.num_frames = 5;
  so.render_lidar = false;
  so.render_right = false;
  so.color = false;
  so.car_distance = 9.0;
  const sim::SyntheticStreet street = sim::GenerateStreet(so);
  double car[2], rest[2];
  for (int floor = 0; floor < 2; ++floor) {
    mvs::PatchMatchOptions o;
    o.min_depth = 1.0;
    o.max_depth = 80.0;
    o.ground_height = so.camera_height;
    o.ground_floor_tolerance = floor ? 0.5 : 0.0;
    mvs::PatchMatch pm(o);
    const auto maps = pm.Run(street.sequence);
    car[floor] = AbsRel(maps, street, true);
    rest[floor] = AbsRel(maps, street, false);
    std::printf("floor %s: AbsRel on the car %.4f, elsewhere %.4f\n", floor ? "on" : "off",
                car[floor], rest[floor]);
  }
  EXPECT_GT(car[0], 0.3);  // the failure mode is there
  // The floor bounds the car's lower part (rays that meet the road near it); its upper part, seen
  // almost level, stays as far as the range allows.
  EXPECT_LT(car[1], 0.85 * car[0]);
  EXPECT_LE(rest[1], 1.02 * rest[0]);
}

}  // namespace
}  // namespace urbanmvs
