// PatchMatch on the synthetic street with LiDAR seeds against random initialization: the seeds must
// rescue the textureless road (where photo-consistency has nothing to hold on to) without hurting
// the textured facades.
#include <cstdio>

#include <gtest/gtest.h>

#include "sensor_street.h"
#include "urbanmvs/core/timer.h"
#include "urbanmvs/mvs/patch_match.h"
#include "urbanmvs/sensors/lidar_provider.h"

namespace urbanmvs::sensors {
namespace {

using testing::ErrorOnLabel;
using testing::SensorStreet;

// Frames 2..5: the ones that see most of the plain road (z 10..16 m), each with three sources.
Sequence RoadFrames() {
  const Sequence& all = SensorStreet().sequence;
  Sequence s = all;
  s.frames.assign(all.frames.begin() + 2, all.frames.begin() + 6);
  s.scans.assign(all.scans.begin() + 2, all.scans.begin() + 6);
  s.right_frames.clear();
  return s;
}

// A reduced schedule that keeps the test near a minute on two cores (PatchMatch on the CPU costs
// ~15 us per pixel and iteration): one scale, two photometric iterations, no planar priors or
// geometric passes.
mvs::PatchMatchOptions ReducedSchedule(uint64_t seed) {
  mvs::PatchMatchOptions o;
  o.min_depth = 1.0;
  o.max_depth = 80.0;
  o.num_scales = 1;
  o.num_photo_iterations = 2;
  o.num_planar_iterations = 0;
  o.num_geom_iterations = 0;
  o.random_seed = seed;
  return o;
}

TEST(SeededPatchMatch, LidarSeedsCutTheTexturelessRoadErrorByAThird) {
  const sim::SyntheticStreet& street = SensorStreet();
  const Sequence seq = RoadFrames();
  auto lidar = MakeLidarSeedProvider();
  const auto seeds = MakeSeedFunction(*lidar, seq);
  double road[2] = {0, 0}, facade[2] = {0, 0};
  int n = 0;
  Timer timer;
  for (uint64_t seed : {1, 2, 3}) {
    for (int seeded = 0; seeded < 2; ++seeded) {
      mvs::PatchMatch pm(ReducedSchedule(seed));
      const std::vector<DepthNormalMaps> maps = pm.Run(seq, seeded ? seeds : nullptr);
      ASSERT_EQ(maps.size(), 4u);
      for (int i = 0; i < 4; ++i) {
        const int f = i + 2;
        const auto r = ErrorOnLabel(maps[i].depth, street.depth[f], street.labels[f],
                                    sim::Label::kRoadTextureless);
        const auto t =
            ErrorOnLabel(maps[i].depth, street.depth[f], street.labels[f], sim::Label::kFacade);
        ASSERT_GT(r.pixels, 1000);
        road[seeded] += r.mean_abs_rel;
        facade[seeded] += t.mean_abs_rel;
        n += seeded;
      }
    }
  }
  for (int k = 0; k < 2; ++k) {
    road[k] /= n;
    facade[k] /= n;
  }
  std::printf(
      "textureless road: random init %.4f, LiDAR seeds %.4f (%.0f%% less); facades %.4f vs %.4f; "
      "%.0f s\n",
      road[0], road[1], 100 * (1 - road[1] / road[0]), facade[0], facade[1], timer.Seconds());
  EXPECT_LE(road[1], 0.7 * road[0]);
  EXPECT_LE(facade[1], 1.1 * facade[0]);
}

}  // namespace
}  // namespace urbanmvs::sensors
