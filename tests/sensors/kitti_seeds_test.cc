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
#include "urbanmvs/io/dataset.h"
#include "urbanmvs/io/kitti_odometry.h"
#include "urbanmvs/sensors/keypoint_provider.h"
#include "urbanmvs/sensors/keypoint_tracker.h"
#include "urbanmvs/sensors/lidar_provider.h"
#include "urbanmvs/studies/seed_study.h"

namespace urbanmvs::sensors {
namespace {

// The seed study is a layer above the providers (studies/).
using studies::DownsampleSequence;
using studies::RunSeedStudy;
using studies::SeedStudyOptions;
using studies::SeedStudyRun;
using studies::StudyProvider;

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
  ASSERT_EQ(runs.size(), 5u);  // unseeded, then each provider and its seeds alone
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
  const SeedStudyRun& keypoints = runs[3];
  EXPECT_EQ(none.provider, "none");
  EXPECT_EQ(keypoints.provider, "keypoints");
  EXPECT_EQ(keypoints.method, "patchmatch");
  // All runs are scored on the same held-out pixels.
  EXPECT_EQ(lidar.metrics.num_gt, none.metrics.num_gt);
  EXPECT_EQ(keypoints.metrics.num_gt, none.metrics.num_gt);
  EXPECT_GT(none.metrics.num_gt, 4 * 2000u);
  // LiDAR seeds (half of the scan's pixels, ~57 % of the image seeded) hold the road where
  // photo-consistency lets wrong planes spread. Without geometric passes no PatchMatch pixel is
  // verified, so the result is the seeds (seed_fallback_views): measured RMSE 11.06 -> 2.36 m,
  // Abs Rel 0.218 -> 0.035 (2026-12-21; before the seed fallback 9.1 m and 0.14).
  EXPECT_LT(lidar.metrics.rmse, 0.95 * none.metrics.rmse);
  EXPECT_LT(lidar.metrics.abs_rel, 0.8 * none.metrics.abs_rel);
  // COLMAP keypoints sit on texture, where unseeded PatchMatch already converges: they change
  // little (measured RMSE 10.75 vs 10.63 m, Abs Rel 0.211 vs 0.212), and must not hurt.
  EXPECT_LT(keypoints.metrics.abs_rel, 1.02 * none.metrics.abs_rel);
  EXPECT_LT(keypoints.metrics.rmse, 1.03 * none.metrics.rmse);
}

// 5 % of the LiDAR points as seeds, scored on the other 95 %, at the scale the CPU allows: the full
// schedule of configs/kitti.yaml (without the refiner) at quarter resolution, 12 frames
// reconstructed and the 10 inner ones scored. Each seeded run is compared with its seeds alone
// (their Delaunay interpolation, SeedProvider::SeedOnlyDepth) on the same pixels.
struct SeedRuns {
  SeedStudyRun none, lidar, alone;
};

SeedRuns FivePercentSeeds(const Sequence& full) {
  const Sequence seq = DownsampleSequence(full, 4);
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
  EXPECT_EQ(runs.size(), 3u);
  for (const SeedStudyRun& r : runs) {
    std::printf("%-6s %-10s %5.0f seeds/frame (%.1f%% of the pixels): Abs Rel %.4f, RMSE %.3f m\n",
                r.provider.c_str(), r.method.c_str(), r.mean_samples, 100 * r.mean_seeded_fraction,
                r.metrics.abs_rel, r.metrics.rmse);
    EXPECT_EQ(r.frames, seq.size() - 2);
  }
  std::printf("Abs Rel inside the seed planes %.4f (the seeds' own %.4f), outside %.4f\n",
              runs[1].abs_rel_seeded, runs[1].seed_abs_rel, runs[1].abs_rel_unseeded);
  return {runs[0], runs[1], runs[2]};
}

// KITTI odometry 04, frames 5..16 at 306 x 92. Measured (2026-12-22, kitti.yaml, the fallback's
// gaps filled along the image's edges): unseeded Abs Rel 0.1012, RMSE 6.97 m; the seeds alone
// 0.0620, 3.184 m; seeded PatchMatch 0.0541, 3.209 m (0.0591, 3.205 m with the linear
// interpolation as the fallback; 0.0714, 6.07 m before any fallback: worse than its seeds).
TEST(KittiSeeds, FivePercentLidarSeedsBeatTheirInterpolationOnTheHighway) {
  URBANMVS_REQUIRE_DATA(dir, "kitti_odometry_04");
  const SeedRuns r = FivePercentSeeds(ReadKitti(dir, 5, 16, true));
  EXPECT_EQ(r.alone.method, "seeds_only");
  EXPECT_EQ(r.alone.metrics.num_gt, r.lidar.metrics.num_gt);
  EXPECT_GT(r.lidar.mean_samples, 300);
  EXPECT_LE(r.lidar.metrics.abs_rel, 0.7 * r.none.metrics.abs_rel);
  // The images add to the LiDAR: an Abs Rel 8 % below the seeds alone, the RMSE within 2 %.
  EXPECT_LT(r.lidar.metrics.abs_rel, 0.92 * r.alone.metrics.abs_rel);
  EXPECT_LT(r.lidar.metrics.rmse, 1.02 * r.alone.metrics.rmse);
  // Inside the seed planes the result is the seeds' own accuracy.
  EXPECT_GT(r.lidar.seed_abs_rel, 0.0);
  EXPECT_LT(r.lidar.abs_rel_seeded, 1.1 * r.lidar.seed_abs_rel);
  EXPECT_EQ(r.none.abs_rel_seeded, 0.0);
}

// KITTI raw drive 0013 (city), frames 10..21 at 310 x 93. Measured (2026-12-22, same config):
// unseeded Abs Rel 0.278, RMSE 8.10 m; the seeds alone 0.0840, 3.833 m; seeded PatchMatch 0.0685,
// 3.668 m (0.0819, 3.815 m with the linear interpolation as the fallback).
TEST(KittiSeeds, FivePercentLidarSeedsBeatTheirInterpolationOnACityStreet) {
  URBANMVS_REQUIRE_DATA(
      drive, "kitti_raw_2011_09_26_drive_0013_f0-59/2011_09_26/2011_09_26_drive_0013_sync");
  io::DatasetOptions d;
  d.first_frame = 10;
  d.last_frame = 21;
  d.load_scans = true;
  const SeedRuns r = FivePercentSeeds(io::ReadDataset(drive, d));
  EXPECT_LE(r.lidar.metrics.abs_rel, 0.3 * r.none.metrics.abs_rel);
  EXPECT_LT(r.lidar.metrics.abs_rel, 0.9 * r.alone.metrics.abs_rel);
  EXPECT_LT(r.lidar.metrics.rmse, 0.98 * r.alone.metrics.rmse);
  EXPECT_LT(r.lidar.abs_rel_seeded, 1.1 * r.lidar.seed_abs_rel);
}

}  // namespace
}  // namespace urbanmvs::sensors
