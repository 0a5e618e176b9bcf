// Seeds on real KITTI odometry 04 (skipped when the data is absent): the COLMAP model's keypoints
// and the built-in tracker's against the LiDAR, and seeded PatchMatch against unseeded at half
// resolution on the CPU.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "test_data.h"
#include "urbanmvs/eval/lidar_ground_truth.h"
#include "urbanmvs/io/config.h"
#include "urbanmvs/io/kitti_odometry.h"
#include "urbanmvs/sensors/keypoint_provider.h"
#include "urbanmvs/sensors/keypoint_tracker.h"
#include "urbanmvs/sensors/lidar_provider.h"
#include "urbanmvs/sensors/seed_study.h"

namespace urbanmvs::sensors {
namespace {

Sequence ReadKitti(const std::string& dir, int first, int last, bool images) {
  io::KittiOdometryOptions o;
  o.first_frame = first;
  o.last_frame = last;
  o.load_images = images;
  o.load_scans = true;
  return io::ReadKittiOdometry(dir, o);
}

struct Errors {
  std::vector<double>
      relative;  // |keypoint depth - LiDAR depth| / LiDAR depth at the keypoint's pixel
  double Median() const {
    std::vector<double> v = relative;
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
  }
  double FractionAbove(double t) const {
    return static_cast<double>(
               std::count_if(relative.begin(), relative.end(), [t](double e) { return e > t; })) /
           relative.size();
  }
};

Errors AgainstLidar(const Sequence& seq, const SeedProvider& provider) {
  Errors e;
  for (int i = 0; i < seq.size(); ++i) {
    const Frame& f = seq.frames[i];
    const ImageF gt = eval::GroundTruthFromLidar(seq.scans[i], seq.T_camera_lidar, f.camera);
    for (const DepthSample& s : provider.Samples(seq, i)) {
      const int x = static_cast<int>(std::floor(s.u + 0.5f)),
                y = static_cast<int>(std::floor(s.v + 0.5f));
      const float g = gt(x, y);
      if (g > 0) e.relative.push_back(std::abs(s.depth - g) / g);
    }
  }
  return e;
}

TEST(KittiSeeds, ColmapKeypointsProjectOntoTheLidarDepth) {
  URBANMVS_REQUIRE_DATA(dir, "kitti_odometry_04");
  const Sequence seq = ReadKitti(dir, 0, 50, false);
  ASSERT_EQ(seq.size(), 51);
  KeypointSeedOptions o;
  o.path = dir + "/colmap_sparse";
  auto provider = MakeKeypointSeedProvider(o);  // alignment auto: by the image names
  provider->Prepare(seq);
  const Errors e = AgainstLidar(seq, *provider);
  std::printf(
      "COLMAP keypoints: %zu on LiDAR pixels, median relative error %.4f, %.3f above 10%%\n",
      e.relative.size(), e.Median(), e.FractionAbove(0.1));
  EXPECT_GT(e.relative.size(), 2000u);
  EXPECT_GT(e.Median(), 0.005);  // data/README.md: 1.4 %
  EXPECT_LT(e.Median(), 0.02);
  EXPECT_LT(e.FractionAbove(0.1), 0.15);  // data/README.md: 9 %
}

TEST(KittiSeeds, TheColmapWorldIsTheKittiWorldShiftedByT2) {
  URBANMVS_REQUIRE_DATA(dir, "kitti_odometry_04");
  const Sequence seq = ReadKitti(dir, 0, 50, false);
  const io::KittiOdometryCalib calib = io::ReadKittiOdometryCalib(dir + "/calib.txt");
  const Eigen::Vector3d t2 = calib.Offset(2);
  // X_colmap = X_kitti + t_2, so T_world_model = [I | -t_2].
  const WorldKeypoints k = ReadColmapKeypoints(dir + "/colmap_sparse");
  const KeypointAlignment a = AlignToSequence(k, seq);
  EXPECT_EQ(a.num_matched, 51);
  EXPECT_LT((a.T_world_model.translation() + t2).norm(), 0.002);
  EXPECT_LT(Eigen::AngleAxisd(a.T_world_model.linear()).angle() * 180 / 3.14159265, 0.01);
  EXPECT_LT(a.max_translation_error, 0.01);
  // The explicit transform of the options gives the same samples.
  KeypointSeedOptions o;
  o.path = dir + "/colmap_sparse";
  o.alignment = KeypointAlignmentMode::kExplicit;
  o.translation_x = -t2.x();
  o.translation_y = -t2.y();
  o.translation_z = -t2.z();
  auto explicit_provider = MakeKeypointSeedProvider(o);
  o.alignment = KeypointAlignmentMode::kColmapImages;
  auto image_provider = MakeKeypointSeedProvider(o);
  explicit_provider->Prepare(seq);
  image_provider->Prepare(seq);
  const SparseDepth a_samples = explicit_provider->Samples(seq, 20);
  const SparseDepth b_samples = image_provider->Samples(seq, 20);
  ASSERT_EQ(a_samples.size(), b_samples.size());
  ASSERT_GT(a_samples.size(), 500u);
  double worst = 0;
  for (size_t i = 0; i < a_samples.size(); ++i) {
    worst = std::max(worst, static_cast<double>(std::abs(a_samples[i].u - b_samples[i].u)));
  }
  EXPECT_LT(worst, 0.05);  // pixels
}

TEST(KittiSeeds, TrackedKeypointsProjectOntoTheLidarDepth) {
  URBANMVS_REQUIRE_DATA(dir, "kitti_odometry_04");
  const Sequence seq = ReadKitti(dir, 0, 20, true);
  KeypointTrackerStats stats;
  WorldKeypoints points = TrackKeypoints(seq, {}, &stats);
  const size_t num_points = points.size();
  KeypointSeedOptions o;
  o.alignment = KeypointAlignmentMode::kExplicit;
  auto provider = MakeKeypointSeedProvider(std::move(points), o, "tracked_keypoints");
  provider->Prepare(seq);
  const Errors e = AgainstLidar(seq, *provider);
  std::printf(
      "tracked keypoints: %zu points (%.1f frames per track), %zu on LiDAR pixels, median relative "
      "error %.4f, %.3f above 10%%\n",
      num_points, stats.mean_track_length, e.relative.size(), e.Median(), e.FractionAbove(0.1));
  EXPECT_GT(num_points, 1000u);
  EXPECT_GT(e.relative.size(), 200u);
  EXPECT_LT(e.Median(), 0.04);
  EXPECT_LT(e.FractionAbove(0.1), 0.3);
}

TEST(KittiSeeds, SeededRunsReduceTheRmseAtHalfResolution) {
  URBANMVS_REQUIRE_DATA(dir, "kitti_odometry_04");
  // Frames 9..14 are reconstructed, 10..13 scored: the first frame's near road is seen by none of
  // its sources (all ahead of it), whatever the seeds.
  const Sequence seq = DownsampleSequence(ReadKitti(dir, 9, 14, true), 2);
  ASSERT_EQ(seq.frames[0].camera.width, 613);
  SeedStudyOptions o;
  o.unscored_edge_frames = 1;
  // Reduced schedule for the CPU (15-30 us per pixel and iteration here): one scale, two
  // photometric iterations.
  o.patch_match.min_depth = 1.0;
  o.patch_match.max_depth = 80.0;
  o.patch_match.num_scales = 1;
  o.patch_match.num_photo_iterations = 2;
  o.patch_match.num_planar_iterations = 0;
  o.patch_match.num_geom_iterations = 0;
  o.counts = {0, -1};
  o.seed_fraction = 0.5;
  std::vector<StudyProvider> providers;
  providers.push_back({"lidar", MakeLidarSeedProvider()});
  KeypointSeedOptions k;
  k.path = dir + "/colmap_sparse";
  providers.push_back({"keypoints", MakeKeypointSeedProvider(k)});
  const std::vector<SeedStudyRun> runs = RunSeedStudy(seq, providers, o);
  ASSERT_EQ(runs.size(), 3u);
  for (const SeedStudyRun& r : runs) {
    std::printf(
        "%-10s %6.0f seeds/frame (%.1f%% of the pixels): RMSE %.3f m, Abs Rel %.4f, completeness "
        "%.3f, "
        "%zu evaluated pixels\n",
        r.provider.c_str(), r.mean_samples, 100 * r.mean_seeded_fraction, r.metrics.rmse,
        r.metrics.abs_rel, r.metrics.completeness, r.metrics.num_evaluated);
    EXPECT_EQ(r.frames, 4);
  }
  const SeedStudyRun& none = runs[0];
  const SeedStudyRun& lidar = runs[1];
  const SeedStudyRun& keypoints = runs[2];
  EXPECT_EQ(none.provider, "none");
  // All runs are scored on the same held-out pixels.
  EXPECT_EQ(lidar.metrics.num_gt, none.metrics.num_gt);
  EXPECT_EQ(keypoints.metrics.num_gt, none.metrics.num_gt);
  EXPECT_GT(none.metrics.num_gt, 4 * 2000u);
  // LiDAR seeds (half of the scan's pixels, ~57 % of the image seeded) hold the road where
  // photo-consistency lets wrong planes spread: measured RMSE 10.6 -> 9.1 m, Abs Rel 0.21 -> 0.14.
  EXPECT_LT(lidar.metrics.rmse, 0.95 * none.metrics.rmse);
  EXPECT_LT(lidar.metrics.abs_rel, 0.8 * none.metrics.abs_rel);
  // COLMAP keypoints sit on texture, where unseeded PatchMatch already converges: they change
  // little (measured RMSE 10.75 vs 10.63 m, Abs Rel 0.211 vs 0.212), and must not hurt.
  EXPECT_LT(keypoints.metrics.abs_rel, 1.02 * none.metrics.abs_rel);
  EXPECT_LT(keypoints.metrics.rmse, 1.03 * none.metrics.rmse);
}

// Issue 4's criterion (5 % of the LiDAR points as seeds, scored on the other 95 %: dense Abs Rel at
// most half of the unseeded run's) at the scale the CPU allows: the full schedule of
// configs/kitti.yaml at quarter resolution (306 x 92), frames 5..16 reconstructed and 6..15 scored.
// Measured (kitti.yaml of 2026-12-13: seed_prior_weight 8, tau 8, N_geom 3): unseeded Abs Rel
// 0.2015, RMSE 11.21 m; seeded 0.0714, 6.07 m; inside the seeds 0.0235 (the seeds' own 0.0236).
// With the seed prior at the planar prior's weight (seed_prior_weight 1) the seeded run stayed at
// 0.128: PatchMatch left the seeded pixels at three times the seeds' own error.
TEST(KittiSeeds, FivePercentLidarSeedsHalveTheAbsRelAtQuarterResolution) {
  URBANMVS_REQUIRE_DATA(dir, "kitti_odometry_04");
  const Sequence seq = DownsampleSequence(ReadKitti(dir, 5, 16, true), 4);
  ASSERT_EQ(seq.frames[0].camera.width, 306);
  SeedStudyOptions o;
  io::Config::Load(testing::SourceDir() + "/configs/kitti.yaml")
      .Read("patch_match", &o.patch_match);
  o.patch_match.backend = mvs::Backend::kCpu;
  o.unscored_edge_frames = 1;
  o.counts = {0, -1};
  o.seed_fraction = 0.05;
  std::vector<StudyProvider> providers;
  providers.push_back({"lidar", MakeLidarSeedProvider()});
  const std::vector<SeedStudyRun> runs = RunSeedStudy(seq, providers, o);
  ASSERT_EQ(runs.size(), 2u);
  const SeedStudyRun& none = runs[0];
  const SeedStudyRun& lidar = runs[1];
  for (const SeedStudyRun& r : runs) {
    std::printf("%-6s %5.0f seeds/frame (%.1f%% of the pixels): Abs Rel %.4f, RMSE %.3f m\n",
                r.provider.c_str(), r.mean_samples, 100 * r.mean_seeded_fraction, r.metrics.abs_rel,
                r.metrics.rmse);
    EXPECT_EQ(r.frames, 10);
  }
  EXPECT_GT(lidar.mean_samples, 300);
  EXPECT_LE(lidar.metrics.abs_rel, 0.5 * none.metrics.abs_rel);
  EXPECT_LT(lidar.metrics.rmse, 0.8 * none.metrics.rmse);
  // Inside the seeded triangles the result keeps the seeds' accuracy (measured 0.025 vs the seeds'
  // 0.024; 0.076 at seed_prior_weight 1); outside them it is worse but better than unseeded.
  std::printf("Abs Rel inside the seeds %.4f (the seeds' own %.4f), outside %.4f\n",
              lidar.abs_rel_seeded, lidar.seed_abs_rel, lidar.abs_rel_unseeded);
  EXPECT_GT(lidar.seed_abs_rel, 0.0);
  EXPECT_LT(lidar.abs_rel_seeded, 1.5 * lidar.seed_abs_rel);
  EXPECT_GT(lidar.abs_rel_unseeded, lidar.abs_rel_seeded);
  EXPECT_EQ(none.abs_rel_seeded, 0.0);
}

}  // namespace
}  // namespace urbanmvs::sensors
