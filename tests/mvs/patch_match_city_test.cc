// PatchMatch without seeds on the city drive (KITTI raw 2011_09_26 drive 0013) on the CPU at a
// quarter of the resolution, under the protocol of docs/PROTOCOL.md: the road plane from the rig
// (the ground hypothesis and the floor below it, configs/kitti.yaml) against the same run without
// it. Frames 8-19 are reconstructed and 10-17 scored (every scored frame has its protocol sources).
// A car drives ahead of the recording car at its speed in these frames: without parallax it
// matches best at the far end of the range, which below the horizon is underground.
#include <cstdio>

#include <gtest/gtest.h>

#include "test_data.h"
#include "urbanmvs/eval/lidar_ground_truth.h"
#include "urbanmvs/eval/metrics_report.h"
#include "urbanmvs/eval/moving_objects.h"
#include "urbanmvs/eval/sequence_evaluation.h"
#include "urbanmvs/io/config.h"
#include "urbanmvs/io/dataset.h"
#include "urbanmvs/mvs/patch_match.h"
#include "urbanmvs/mvs/source_views.h"
#include "urbanmvs/refine/graph_refiner.h"

namespace urbanmvs {
namespace {

struct CityScores {
  eval::DepthMetrics dense, on_static;
};

CityScores Reconstruct(const Sequence& seq, double ground_height) {
  mvs::PatchMatchOptions options;
  refine::RefinerOptions refiner_options;
  const io::Config config = io::Config::Load(testing::SourceDir() + "/configs/kitti.yaml");
  config.Read("patch_match", &options);
  config.Read("refine", &refiner_options);
  options.backend = refiner_options.backend = mvs::Backend::kCpu;
  options.ground_height = ground_height;
  refine::GraphRefiner refiner(refiner_options);
  mvs::PatchMatch pm(options);
  pm.SetRefiner(&refiner);
  const std::vector<DepthNormalMaps> maps = pm.Run(seq);

  std::vector<Pose> poses;
  for (const Frame& f : seq.frames) poses.push_back(f.T_world_camera);
  mvs::PatchMatchOptions protocol;
  std::vector<std::vector<int>> sources;
  for (const auto& s : mvs::SelectSourceViews(poses, protocol)) sources.push_back(s.sources);
  std::vector<ImageF> depth;
  for (const DepthNormalMaps& m : maps) depth.push_back(m.depth);
  const std::vector<int> scored = {2, 3, 4, 5, 6, 7, 8, 9};
  std::vector<ImageU8> still(seq.frames.size());
  for (int i : scored) {
    eval::LidarDepthOptions gt_options;
    gt_options.occlusion_window = eval::ScaledOcclusionWindow(seq.frames[i].camera.fx);
    const ImageF gt = eval::GroundTruthFromLidar(seq.scans[i], seq.T_camera_lidar,
                                                 seq.frames[i].camera, gt_options);
    still[i] = eval::MovingObjectMask(seq, i, gt);
    for (size_t k = 0; k < still[i].size(); ++k) still[i].data()[k] = !still[i].data()[k];
  }
  CityScores out;
  const eval::SequenceEvaluation q = eval::EvaluateSequence(seq, depth, sources, scored);
  out.dense = q.dense.Mean();
  out.on_static = eval::EvaluateSequence(seq, depth, sources, scored, still).dense.Mean();
  std::printf("ground_height %.2f m: dense AbsRel %.4f RMSE %.3f m, static pixels AbsRel %.4f\n",
              ground_height, out.dense.abs_rel, out.dense.rmse, out.on_static.abs_rel);
  return out;
}

TEST(PatchMatchCity, TheRoadPlaneFromTheRigCutsTheError) {
  URBANMVS_REQUIRE_DATA(
      dir, "kitti_raw_2011_09_26_drive_0013_f0-59/2011_09_26/2011_09_26_drive_0013_sync");
  io::DatasetOptions dataset;
  dataset.first_frame = 8;
  dataset.last_frame = 19;
  dataset.grey = true;
  dataset.load_scans = true;
  Sequence seq = io::ReadDataset(dir, dataset);
  ASSERT_EQ(seq.size(), 12);
  for (Frame& f : seq.frames) {
    for (int t = 0; t < 2; ++t) {
      f.image = Downsample2x(f.image);
      f.camera = f.camera.Downsampled();
    }
  }
  mvs::PatchMatchOptions shipped;
  io::Config::Load(testing::SourceDir() + "/configs/kitti.yaml").Read("patch_match", &shipped);
  ASSERT_GT(shipped.ground_height, 0.0);
  ASSERT_GT(shipped.ground_floor_tolerance, 0.0);
  const CityScores without = Reconstruct(seq, 0.0);
  const CityScores with = Reconstruct(seq, shipped.ground_height);
  EXPECT_LT(with.dense.abs_rel, 0.6 * without.dense.abs_rel);
  EXPECT_LT(with.dense.rmse, 0.8 * without.dense.rmse);
  EXPECT_LT(with.on_static.abs_rel, 0.6 * without.on_static.abs_rel);
  EXPECT_GE(with.dense.completeness, 0.99);
}

}  // namespace
}  // namespace urbanmvs
