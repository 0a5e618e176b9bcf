// The "lidar" provider on the synthetic street: visible samples, occlusion, planes against the
// exact depth.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "sensor_street.h"
#include "sensors_test_util.h"
#include "urbanmvs/sensors/lidar_provider.h"

namespace urbanmvs::sensors {
namespace {

using testing::SensorStreet;

double Median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

TEST(LidarProvider, SamplesAreTheVisibleNearestPointsAtTheirProjection) {
  const sim::SyntheticStreet& street = SensorStreet();
  const Sequence& seq = street.sequence;
  const int f = 3;
  LidarSeedOptions o;
  const SparseDepth samples =
      LidarSamples(seq.scans[f], seq.T_camera_lidar, seq.frames[f].camera, o);
  o.occlusion_window = 1;
  const SparseDepth unfiltered =
      LidarSamples(seq.scans[f], seq.T_camera_lidar, seq.frames[f].camera, o);
  EXPECT_GT(samples.size(), 1000u);
  EXPECT_LT(samples.size(), unfiltered.size());  // points behind poles and signs are dropped
  // Each sample sits within half a pixel of a pixel centre of its own, at most one per pixel.
  std::vector<uint8_t> used(320 * 96, 0);
  std::vector<double> errors;
  for (const DepthSample& s : samples) {
    const int x = static_cast<int>(std::floor(s.u + 0.5f)),
              y = static_cast<int>(std::floor(s.v + 0.5f));
    ASSERT_TRUE(x >= 0 && y >= 0 && x < 320 && y < 96);
    EXPECT_EQ(used[y * 320 + x]++, 0);
    const float gt = street.depth[f](x, y);
    if (gt > 0) errors.push_back(std::abs(s.depth - gt) / gt);
  }
  // Range noise 2 cm and up to half a pixel between the point and the pixel centre.
  const double median = Median(errors);
  std::printf("%zu lidar samples (%zu before the occlusion filter), median error %.4f\n",
              samples.size(), unfiltered.size(), median);
  EXPECT_LT(median, 0.01);
}

// Accumulated LiDAR on the static street: the neighbours' scans, moved into the frame with the
// known poses, make the seeds denser at the same accuracy; a neighbour's point in the frame's
// free space (a moved object) is dropped.
TEST(LidarProvider, AccumulatedScansDensifyTheSeedsAtTheSameAccuracy) {
  const sim::SyntheticStreet& street = SensorStreet();
  const Sequence& seq = street.sequence;
  const int f = 3;
  auto errors_of = [&](const SparseDepth& samples) {
    std::vector<double> e;
    for (const DepthSample& s : samples) {
      const int x = static_cast<int>(std::floor(s.u + 0.5f)),
                y = static_cast<int>(std::floor(s.v + 0.5f));
      const float gt = street.depth[f](x, y);
      if (gt > 0) e.push_back(std::abs(s.depth - gt) / gt);
    }
    return e;
  };
  LidarSeedOptions o;
  const SparseDepth own = LidarSamples(seq.scans[f], seq.T_camera_lidar, seq.frames[f].camera, o);
  o.accumulate_frames = 2;
  auto provider = MakeLidarSeedProvider(o);
  provider->Prepare(seq);
  const SparseDepth accumulated = provider->Samples(seq, f);
  const double median_own = Median(errors_of(own)), median_acc = Median(errors_of(accumulated));
  std::printf("own scan %zu samples (median error %.4f), frames %d..%d %zu (%.4f)\n", own.size(),
              median_own, f - 2, f + 2, accumulated.size(), median_acc);
  EXPECT_GT(accumulated.size(), 1.3 * own.size());  // measured 13,289 -> 19,397
  EXPECT_LT(median_acc, 0.01);
  // The scan of frame f holds its own points first, unchanged.
  const LidarScan scan = AccumulatedScan(seq, f, 2, o);
  ASSERT_GT(scan.points.size(), seq.scans[f].points.size());
  EXPECT_EQ(scan.points[0], seq.scans[f].points[0]);
  EXPECT_EQ(AccumulatedScan(seq, f, 0, o).points.size(), seq.scans[f].points.size());
  // Of two points a neighbour puts on the ray of one of frame f's own points, the one in front of
  // it (where frame f's laser saw through: a car that has moved) is dropped, the one behind kept.
  Sequence ghost = seq;
  ghost.scans[f - 1].points.clear();
  ghost.scans[f + 1].points.clear();
  Eigen::Vector3d X_own = Eigen::Vector3d::Zero();
  for (const Eigen::Vector4f& p : seq.scans[f].points) {
    X_own = seq.T_camera_lidar * p.head<3>().cast<double>();
    const Eigen::Vector2d uv = seq.frames[f].camera.Project(X_own);
    if (X_own.z() > 2.0 && seq.frames[f].camera.InImage(uv.x(), uv.y())) break;
  }
  ASSERT_GT(X_own.z(), 2.0);
  const Pose T_next_f = (seq.frames[f + 1].T_world_camera * seq.T_camera_lidar).inverse() *
                        seq.frames[f].T_world_camera;
  for (double scale : {0.5, 1.5}) {
    const Eigen::Vector3d X = T_next_f * (scale * X_own);
    ghost.scans[f + 1].points.emplace_back(X.x(), X.y(), X.z(), 0.5f);
  }
  const LidarScan kept = AccumulatedScan(ghost, f, 1, o);
  ASSERT_EQ(kept.points.size(), seq.scans[f].points.size() + 1);
  const Eigen::Vector3d back = seq.T_camera_lidar * kept.points.back().head<3>().cast<double>();
  EXPECT_NEAR(back.z(), 1.5 * X_own.z(), 1e-3);
  LidarSeedOptions bad;
  bad.accumulate_frames = -1;
  std::string error;
  EXPECT_FALSE(bad.Check(&error));
  EXPECT_NE(error.find("accumulate_frames"), std::string::npos);
}

TEST(LidarProvider, TrianglePlanesMatchTheRoad) {
  const sim::SyntheticStreet& street = SensorStreet();
  auto provider = MakeLidarSeedProvider();
  EXPECT_EQ(provider->name(), "lidar");
  provider->Prepare(street.sequence);
  const int f = 3;
  const SeedResult r = provider->Compute(street.sequence, f);
  EXPECT_EQ(r.num_raw_samples, r.samples.size());
  std::vector<double> road, all;
  int road_pixels = 0, road_seeded = 0;
  for (int y = 0; y < 96; ++y) {
    for (int x = 0; x < 320; ++x) {
      const float gt = street.depth[f](x, y);
      const uint8_t label = street.labels[f](x, y);
      const bool on_road = label == static_cast<uint8_t>(sim::Label::kRoad) ||
                           label == static_cast<uint8_t>(sim::Label::kRoadTextureless);
      road_pixels += on_road && gt > 0;
      if (!r.map.valid(x, y) || !(gt > 0)) continue;
      const double e = std::abs(r.map.depth(x, y) - gt) / gt;
      all.push_back(e);
      if (on_road) {
        road.push_back(e);
        ++road_seeded;
      }
    }
  }
  std::printf("lidar seeds: %zu pixels, %d of %d road pixels; median error road %.4f, all %.4f\n",
              r.map.NumSeeded(), road_seeded, road_pixels, Median(road), Median(all));
  EXPECT_GT(road_seeded, 0.8 * road_pixels);  // the LiDAR covers the road ahead
  EXPECT_LT(Median(road), 0.005);
  EXPECT_LT(Median(all), 0.01);
}

TEST(LidarProvider, QualityControlsActOnThePointsBeforeTriangulation) {
  const sim::SyntheticStreet& street = SensorStreet();
  LidarSeedOptions o;
  o.quality.max_samples = 50;
  auto provider = MakeLidarSeedProvider(o);
  provider->Prepare(street.sequence);
  const SeedResult r = provider->Compute(street.sequence, 2);
  EXPECT_EQ(r.samples.size(), 50u);
  EXPECT_GT(r.num_raw_samples, 1000u);
  auto full = MakeLidarSeedProvider();
  full->Prepare(street.sequence);
  EXPECT_LT(r.map.NumSeeded(), full->Compute(street.sequence, 2).map.NumSeeded());
}

TEST(LidarProvider, DensifyModeSeedsWindows) {
  const sim::SyntheticStreet& street = SensorStreet();
  LidarSeedOptions o;
  o.mode = LidarSeedMode::kDensify;
  o.window = 1;
  auto provider = MakeLidarSeedProvider(o);
  provider->Prepare(street.sequence);
  const SeedResult r = provider->Compute(street.sequence, 1);
  EXPECT_EQ(r.map.NumSeeded(), r.samples.size());
}

TEST(LidarProvider, NeedsScansAndTheExtrinsic) {
  Sequence seq = SensorStreet().sequence;
  seq.source = "street-without-scans";
  seq.scans.clear();
  auto provider = MakeLidarSeedProvider();
  testing::ExpectInputError([&] { provider->Prepare(seq); }, "street-without-scans",
                            "needs one LiDAR scan per frame");
  seq = SensorStreet().sequence;
  seq.source = "street-without-extrinsic";
  seq.has_lidar_extrinsic = false;
  testing::ExpectInputError([&] { provider->Prepare(seq); }, "street-without-extrinsic",
                            "LiDAR extrinsic");
  LidarSeedOptions bad;
  bad.occlusion_window = 4;
  EXPECT_THROW(MakeLidarSeedProvider(bad), std::invalid_argument);
}

TEST(LidarProvider, MasksRemoveSeeds) {
  Sequence seq = SensorStreet().sequence;
  for (Frame& f : seq.frames) {
    f.mask = ImageU8(320, 96, 1, 255);
    for (int y = 48; y < 96; ++y) {
      for (int x = 0; x < 320; ++x) f.mask(x, y) = 0;
    }
  }
  LidarSeedOptions o;
  o.mode = LidarSeedMode::kDensify;
  o.window = 1;
  auto provider = MakeLidarSeedProvider(o);
  provider->Prepare(seq);
  const SeedResult r = provider->Compute(seq, 2);
  EXPECT_LT(r.samples.size(), r.num_raw_samples);
  for (const DepthSample& s : r.samples) EXPECT_LT(std::floor(s.v + 0.5f), 48);
}

}  // namespace
}  // namespace urbanmvs::sensors
