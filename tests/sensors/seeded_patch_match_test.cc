// PatchMatch on the synthetic street with LiDAR seeds against random initialization: the seeds must
// rescue the textureless road (where photo-consistency has nothing to hold on to) without hurting
// the textured facades. On both backends (the CUDA half is skipped without a GPU); seeded CUDA runs
// agree with the CPU reference.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "sensor_street.h"
#include "urbanmvs/core/timer.h"
#include "urbanmvs/gpu/device.h"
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
mvs::PatchMatchOptions ReducedSchedule(uint64_t seed, mvs::Backend backend = mvs::Backend::kCpu) {
  mvs::PatchMatchOptions o;
  o.backend = backend;
  o.min_depth = 1.0;
  o.max_depth = 80.0;
  o.num_scales = 1;
  o.num_photo_iterations = 2;
  o.num_planar_iterations = 0;
  o.num_geom_iterations = 0;
  o.random_seed = seed;
  return o;
}

void SkipWithoutGpu(mvs::Backend backend) {
  if (backend == mvs::Backend::kCuda && gpu::DeviceCount() == 0) {
    GTEST_SKIP() << "no CUDA device: " << gpu::DeviceDescription(0);
  }
}

std::string BackendName(const ::testing::TestParamInfo<mvs::Backend>& backend) {
  return mvs::ToString(backend.param);
}

class SeededPatchMatch : public ::testing::TestWithParam<mvs::Backend> {};

TEST_P(SeededPatchMatch, LidarSeedsCutTheTexturelessRoadErrorByAThird) {
  SkipWithoutGpu(GetParam());
  if (::testing::Test::IsSkipped()) return;
  const sim::SyntheticStreet& street = SensorStreet();
  const Sequence seq = RoadFrames();
  auto lidar = MakeLidarSeedProvider();
  const auto seeds = MakeSeedFunction(*lidar, seq);
  double road[2] = {0, 0}, facade[2] = {0, 0};
  int n = 0;
  Timer timer;
  for (uint64_t seed : {1, 2, 3}) {
    for (int seeded = 0; seeded < 2; ++seeded) {
      mvs::PatchMatch pm(ReducedSchedule(seed, GetParam()));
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
      "%s: textureless road: random init %.4f, LiDAR seeds %.4f (%.0f%% less); facades %.4f vs "
      "%.4f; %.0f s\n",
      mvs::ToString(GetParam()), road[0], road[1], 100 * (1 - road[1] / road[0]), facade[0],
      facade[1], timer.Seconds());
  EXPECT_LE(road[1], 0.7 * road[0]);
  EXPECT_LE(facade[1], 1.1 * facade[0]);
}

INSTANTIATE_TEST_SUITE_P(Backends, SeededPatchMatch,
                         ::testing::Values(mvs::Backend::kCpu, mvs::Backend::kCuda), BackendName);

TEST(SeededPatchMatchCuda, AgreesWithTheCpuReference) {
  SkipWithoutGpu(mvs::Backend::kCuda);
  if (::testing::Test::IsSkipped()) return;
  const Sequence seq = RoadFrames();
  auto lidar = MakeLidarSeedProvider();
  const auto seeds = MakeSeedFunction(*lidar, seq);
  std::vector<DepthNormalMaps> maps[2];
  for (int b = 0; b < 2; ++b) {
    mvs::PatchMatchOptions o =
        ReducedSchedule(1, b == 0 ? mvs::Backend::kCpu : mvs::Backend::kCuda);
    o.cuda_exact_arithmetic = true;
    mvs::PatchMatch pm(o);
    maps[b] = pm.Run(seq, seeds);
  }
  for (int i = 0; i < 4; ++i) {
    size_t n = 0, ok = 0;
    for (size_t k = 0; k < maps[0][i].depth.size(); ++k) {
      const float a = maps[0][i].depth.data()[k], c = maps[1][i].depth.data()[k];
      ++n;
      ok += a > 0 && c > 0 && std::abs(a - c) <= 0.005f * std::max(a, c);
    }
    EXPECT_GE(static_cast<double>(ok) / n, 0.99) << "frame " << i;
  }
}

}  // namespace
}  // namespace urbanmvs::sensors
