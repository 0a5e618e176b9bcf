// The built-in tracker's keypoints against the LiDAR on the two real sets at full resolution
// (skipped when the data is absent): points per frame, relative depth error at the pixels the
// frame's own scan hits (the protocol's ground truth, occlusion filtered), and coverage.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "test_data.h"
#include "urbanmvs/eval/lidar_ground_truth.h"
#include "urbanmvs/io/dataset.h"
#include "urbanmvs/sensors/tracked_keypoint_provider.h"

namespace urbanmvs::sensors {
namespace {

struct KeypointQuality {
  double per_frame = 0;  // samples per frame, mean over the frames
  size_t min_per_frame = 0;
  std::vector<double> relative;  // |keypoint depth - LiDAR depth| / LiDAR depth
  double coverage = 0;  // share of the 32 x 32 cells with ground truth that hold a keypoint
  double seconds = 0;   // Prepare(): tracking, triangulation, refinement

  double Median() const {
    std::vector<double> v = relative;
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
  }
  double Mean() const {
    double sum = 0;
    for (double e : relative) sum += e;
    return sum / static_cast<double>(relative.size());
  }
};

KeypointQuality Measure(const Sequence& seq, const TrackedKeypointSeedOptions& options = {}) {
  KeypointQuality q;
  auto provider = MakeTrackedKeypointSeedProvider(options);
  const auto start = std::chrono::steady_clock::now();
  provider->Prepare(seq);
  q.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  q.min_per_frame = static_cast<size_t>(-1);
  size_t total = 0;
  for (int i = 0; i < seq.size(); ++i) {
    const Frame& f = seq.frames[i];
    const ImageF gt = eval::GroundTruthFromLidar(seq.scans[i], seq.T_camera_lidar, f.camera);
    const SparseDepth samples = provider->Samples(seq, i);
    total += samples.size();
    q.min_per_frame = std::min(q.min_per_frame, samples.size());
    const int cell = 32, gw = (gt.width() + cell - 1) / cell, gh = (gt.height() + cell - 1) / cell;
    std::vector<char> has_gt(gw * gh, 0), has_keypoint(gw * gh, 0);
    for (int y = 0; y < gt.height(); ++y) {
      for (int x = 0; x < gt.width(); ++x) {
        if (gt(x, y) > 0) has_gt[(y / cell) * gw + x / cell] = 1;
      }
    }
    for (const DepthSample& s : samples) {
      const int x = static_cast<int>(std::floor(s.u + 0.5f)),
                y = static_cast<int>(std::floor(s.v + 0.5f));
      has_keypoint[(y / cell) * gw + x / cell] = 1;
      const float g = gt(x, y);
      if (g > 0) q.relative.push_back(std::abs(s.depth - g) / g);
    }
    int cells = 0, covered = 0;
    for (int c = 0; c < gw * gh; ++c) {
      cells += has_gt[c];
      covered += has_gt[c] && has_keypoint[c];
    }
    q.coverage += cells > 0 ? static_cast<double>(covered) / cells : 0.0;
  }
  q.per_frame = static_cast<double>(total) / seq.size();
  q.coverage /= seq.size();
  std::printf(
      "%d frames: %.0f keypoints per frame (fewest %zu), %zu on LiDAR pixels, relative depth error "
      "median %.4f mean %.4f, coverage %.3f, %.1f s\n",
      seq.size(), q.per_frame, q.min_per_frame, q.relative.size(), q.Median(), q.Mean(), q.coverage,
      q.seconds);
  return q;
}

Sequence Read(const std::string& path) {
  io::DatasetOptions d;
  d.load_scans = true;
  return io::ReadDataset(path, d);
}

// Odometry 04, all 51 frames (ground-truth poses). Measured (2026-12-22, this test): 2,334 per
// frame, median 1.33 % (before this tracker: 460 per frame, 2.29 %).
TEST(KittiKeypoints, TrackedKeypointsOnTheHighwayAreWithinThreePercent) {
  URBANMVS_REQUIRE_DATA(dir, "kitti_odometry_04");
  const KeypointQuality q = Measure(Read(dir));
  EXPECT_GE(q.per_frame, 1000);
  EXPECT_GT(q.relative.size(), 2000u);
  EXPECT_LE(q.Median(), 0.03);
  EXPECT_LE(q.Mean(), 0.05);
}

// Drive 0013, all 60 frames (GPS/IMU poses). Measured (2026-12-22): 1,108 per frame, median 3.67 %
// (before: 300 per frame, 6.17 %). The 3 % of issue 13 is not met here: where the OXTS heading
// and the images disagree on the direction of travel (frames 15-40, up to 2-3 degrees by the
// essential matrix) the depths are off by +8 % left and -11 % right of the focus of expansion;
// over frames 0-9 and 50-59 the median is 1.7-2.4 % (docs/BENCHMARKS.md, "Tracked keypoints").
TEST(KittiKeypoints, TrackedKeypointsOnTheCityStreet) {
  URBANMVS_REQUIRE_DATA(
      drive, "kitti_raw_2011_09_26_drive_0013_f0-59/2011_09_26/2011_09_26_drive_0013_sync");
  const KeypointQuality q = Measure(Read(drive));
  EXPECT_GE(q.per_frame, 1000);
  EXPECT_GT(q.relative.size(), 1000u);
  EXPECT_LE(q.Median(), 0.045);
}

}  // namespace
}  // namespace urbanmvs::sensors
