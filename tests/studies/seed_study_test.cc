// The seed study on the synthetic street: the sweep, the shared held-out evaluation set, the CSV
// and the plot.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <gtest/gtest.h>

#include "sensor_street.h"
#include "test_data.h"
#include "urbanmvs/core/error.h"
#include "urbanmvs/eval/lidar_ground_truth.h"
#include "urbanmvs/io/colmap_model.h"
#include "urbanmvs/io/image_io.h"
#include "urbanmvs/sensors/keypoint_provider.h"
#include "urbanmvs/sensors/lidar_provider.h"
#include "urbanmvs/sim/street_io.h"
#include "urbanmvs/studies/seed_study.h"

namespace urbanmvs::studies {
namespace {

using sensors::KeypointSeedOptions;
using sensors::MakeKeypointSeedProvider;
using sensors::MakeLidarSeedProvider;

using sensors::testing::SensorStreet;

Sequence RoadFrames() {
  const Sequence& all = SensorStreet().sequence;
  Sequence s = all;
  s.frames.assign(all.frames.begin() + 2, all.frames.begin() + 6);
  s.scans.assign(all.scans.begin() + 2, all.scans.begin() + 6);
  s.right_frames.assign(all.right_frames.begin() + 2, all.right_frames.begin() + 6);
  return s;
}

SeedStudyOptions TinyStudy() {
  SeedStudyOptions o;
  o.patch_match.min_depth = 1.0;
  o.patch_match.max_depth = 80.0;
  o.patch_match.num_scales = 1;
  o.patch_match.num_photo_iterations = 1;
  o.patch_match.num_planar_iterations = 0;
  o.patch_match.num_geom_iterations = 0;
  o.counts = {0, 50, -1};
  o.noise_percent = {0, 20};
  return o;
}

// The sweep of TinyStudy() with LiDAR and COLMAP keypoint seeds, run once.
const std::vector<SeedStudyRun>& TinyRuns() {
  static const std::vector<SeedStudyRun> runs = [] {
    const std::string dir = urbanmvs::testing::TempDir("study_colmap");
    io::WriteColmapModelText(dir, sim::KeypointModel(SensorStreet()));
    std::vector<StudyProvider> providers;
    providers.push_back({"lidar", MakeLidarSeedProvider()});
    KeypointSeedOptions k;
    k.path = dir;
    providers.push_back({"keypoints", MakeKeypointSeedProvider(k)});
    return RunSeedStudy(RoadFrames(), providers, TinyStudy());
  }();
  return runs;
}

TEST(SeedStudy, SweepsCountsAndNoisePerProviderAfterOneBaseline) {
  const std::vector<SeedStudyRun>& runs = TinyRuns();
  // 1 unseeded + 2 providers x 2 noise levels x 2 counts, each PatchMatch run followed by its seeds
  // alone.
  ASSERT_EQ(runs.size(), 17u);
  EXPECT_EQ(runs[0].provider, "none");
  EXPECT_EQ(runs[0].method, "patchmatch");
  EXPECT_EQ(runs[0].mean_samples, 0);
  const char* providers[] = {"lidar",     "lidar",     "lidar",     "lidar",
                             "keypoints", "keypoints", "keypoints", "keypoints"};
  const int counts[] = {50, -1, 50, -1, 50, -1, 50, -1};
  const double noise[] = {0, 0, 20, 20, 0, 0, 20, 20};
  for (int i = 0; i < 8; ++i) {
    for (int alone = 0; alone < 2; ++alone) {
      const SeedStudyRun& r = runs[1 + 2 * i + alone];
      EXPECT_EQ(r.method, alone ? "seeds_only" : "patchmatch");
      EXPECT_EQ(r.provider, providers[i]);
      EXPECT_EQ(r.requested_count, counts[i]);
      EXPECT_EQ(r.noise_percent, noise[i]);
      EXPECT_EQ(r.frames, 4);
      if (counts[i] == 50) {
        EXPECT_EQ(r.mean_samples, 50);
      }
      // Every run, the seeds alone too, is scored on the same held-out pixels; the seeds alone
      // cover every pixel (the nearest seed outside their triangles).
      EXPECT_EQ(r.metrics.num_gt, runs[0].metrics.num_gt);
      EXPECT_EQ(r.metrics.completeness, 1.0);
    }
  }
  // All LiDAR seeds: the seed half of ~6000 visible points per frame.
  EXPECT_GT(runs[3].mean_samples, 2000);
  EXPECT_GT(runs[3].mean_seeded_fraction, 0.4);
  for (const SeedStudyRun& r : runs) {
    std::printf("%-10s %-10s n=%5d noise %2.0f%%: %7.1f seeds/frame, RMSE %.3f, Abs Rel %.4f\n",
                r.provider.c_str(), r.method.c_str(), r.requested_count, r.noise_percent,
                r.mean_samples, r.metrics.rmse, r.metrics.abs_rel);
  }
  // Seeds help, more seeds help more, clean seeds help more than noisy ones.
  const SeedStudyRun &none = runs[0], &lidar50 = runs[1], &lidar_all = runs[3],
                     &lidar_all_noisy = runs[7];
  EXPECT_LT(lidar_all.metrics.abs_rel, 0.8 * none.metrics.abs_rel);
  EXPECT_LT(lidar_all.metrics.abs_rel, lidar50.metrics.abs_rel);
  EXPECT_LT(lidar_all.metrics.abs_rel, lidar_all_noisy.metrics.abs_rel);
  EXPECT_LT(runs[11].metrics.abs_rel, none.metrics.abs_rel);  // all keypoints
  // The seeds alone: more seeds, a better interpolation; noise makes it worse.
  const SeedStudyRun &alone50 = runs[2], &alone_all = runs[4], &alone_noisy = runs[8];
  EXPECT_LT(alone_all.metrics.abs_rel, alone50.metrics.abs_rel);
  EXPECT_LT(alone_all.metrics.abs_rel, alone_noisy.metrics.abs_rel);
  EXPECT_EQ(alone_all.mean_samples, lidar_all.mean_samples);
}

TEST(SeedStudy, TheEvaluationSetHoldsNoSeedPixel) {
  const SeedStudyRun& none = TinyRuns()[0];
  // Ground truth of the full scans: the held-out half of the pixels remains.
  const Sequence seq = RoadFrames();
  size_t full = 0;
  for (int i = 0; i < seq.size(); ++i) {
    eval::LidarDepthOptions o;
    o.occlusion_window = eval::ScaledOcclusionWindow(seq.frames[i].camera.fx);
    const ImageF gt =
        eval::GroundTruthFromLidar(seq.scans[i], seq.T_camera_lidar, seq.frames[i].camera, o);
    for (float d : gt.vector()) full += d > 0;
  }
  const double kept = static_cast<double>(none.metrics.num_gt) / full;
  std::printf("evaluation pixels: %zu of %zu ground-truth pixels (%.3f)\n", none.metrics.num_gt,
              full, kept);
  EXPECT_GT(kept, 0.45);
  EXPECT_LT(kept, 0.55);
}

TEST(SeedStudy, CsvHasOneRowPerRun) {
  const std::vector<SeedStudyRun>& runs = TinyRuns();
  const std::string dir = urbanmvs::testing::TempDir("study_csv");
  WriteSeedStudyCsv(dir + "/s.csv", runs);
  std::ifstream in(dir + "/s.csv");
  std::string header, line;
  std::getline(in, header);
  EXPECT_EQ(header,
            "provider,method,requested_count,noise_percent,mean_samples,mean_seeded_fraction,"
            "abs_rel,sq_rel,rmse,rmse_log,"
            "delta1,delta2,delta3,completeness,num_gt,num_evaluated,frames,seconds,abs_rel_seeded,"
            "seed_abs_rel,abs_rel_unseeded");
  int rows = 0;
  while (std::getline(in, line)) {
    std::vector<std::string> fields;
    std::stringstream s(line);
    std::string f;
    while (std::getline(s, f, ',')) fields.push_back(f);
    ASSERT_EQ(fields.size(), 21u) << line;
    EXPECT_EQ(fields[0], runs[rows].provider);
    EXPECT_EQ(fields[1], runs[rows].method);
    EXPECT_EQ(std::stoi(fields[2]), runs[rows].requested_count);
    EXPECT_NEAR(std::stod(fields[8]), runs[rows].metrics.rmse, 1e-5 * runs[rows].metrics.rmse);
    ++rows;
  }
  EXPECT_EQ(rows, 17);
  EXPECT_THROW(WriteSeedStudyCsv(dir + "/missing/s.csv", runs), InputError);
}

TEST(SeedStudy, PlotDrawsBothPanelsWithALinePerSeries) {
  const std::vector<SeedStudyRun>& runs = TinyRuns();
  const ImageU8 plot = DrawSeedStudyPlot(runs, "data: synthetic street");
  ASSERT_EQ(plot.width(), 1280);
  ASSERT_EQ(plot.height(), 560);
  ASSERT_EQ(plot.channels(), 3);
  // Colours of the series: lidar blue (31, 119, 180) and keypoints orange (255, 127, 14), in both
  // panels.
  int white = 0, blue[2] = {0, 0}, orange[2] = {0, 0}, dark = 0;
  for (int y = 0; y < plot.height(); ++y) {
    for (int x = 0; x < plot.width(); ++x) {
      const int r = plot(x, y, 0), g = plot(x, y, 1), b = plot(x, y, 2);
      white += r == 255 && g == 255 && b == 255;
      dark += r < 60 && g < 60 && b < 60;
      blue[x >= 640] += r == 31 && g == 119 && b == 180;
      orange[x >= 640] += r == 255 && g == 127 && b == 14;
    }
  }
  EXPECT_GT(white, 0.7 * plot.num_pixels());
  EXPECT_GT(dark, 2000);  // axes, ticks, labels
  for (int panel = 0; panel < 2; ++panel) {
    EXPECT_GT(blue[panel], 150) << panel;
    EXPECT_GT(orange[panel], 150) << panel;
  }
  const std::string dir = urbanmvs::testing::TempDir("study_png");
  WriteSeedStudyPlot(dir + "/s.png", runs);
  const ImageU8 back = io::ReadImage(dir + "/s.png");
  EXPECT_EQ(back.width(), 1280);
  EXPECT_EQ(back.channels(), 3);
  EXPECT_THROW(DrawSeedStudyPlot(runs, "", 100, 100), std::invalid_argument);
}

TEST(SeedStudy, DownsampleSequenceHalvesImagesCamerasAndMasks) {
  Sequence seq = RoadFrames();
  seq.frames[0].mask = ImageU8(320, 96, 1, 255);
  seq.frames[0].mask(11, 7) = 0;
  const Sequence half = DownsampleSequence(seq, 2);
  ASSERT_EQ(half.size(), seq.size());
  EXPECT_EQ(half.frames[0].image.width(), 160);
  EXPECT_EQ(half.frames[0].camera.width, 160);
  EXPECT_EQ(half.frames[0].camera.fx, seq.frames[0].camera.Downsampled().fx);
  EXPECT_EQ(half.right_frames[1].image.height(), 48);
  EXPECT_EQ(half.scans[2].points.size(), seq.scans[2].points.size());
  EXPECT_EQ(half.frames[0].mask(5, 3), 0);
  EXPECT_EQ(half.frames[0].mask(6, 3), 255);
  EXPECT_EQ(DownsampleSequence(seq, 4).frames[0].camera.width, 80);
  EXPECT_THROW(DownsampleSequence(seq, 3), std::invalid_argument);
}

TEST(SeedStudy, OptionsAndInputsAreChecked) {
  SeedStudyOptions o = TinyStudy();
  std::string error;
  EXPECT_TRUE(o.Check(&error)) << error;
  o.seed_fraction = 1.0;
  EXPECT_FALSE(o.Check(&error));
  EXPECT_NE(error.find("seed_fraction"), std::string::npos);
  o = TinyStudy();
  o.counts = {0, -2};
  EXPECT_FALSE(o.Check(&error));
  EXPECT_NE(error.find("counts"), std::string::npos);
  o = TinyStudy();
  o.noise_percent = {-1};
  EXPECT_FALSE(o.Check(&error));
  EXPECT_NE(error.find("noise_percent"), std::string::npos);
  o = TinyStudy();
  o.patch_match.num_sources = 0;
  EXPECT_FALSE(o.Check(&error));
  EXPECT_NE(error.find("patch_match.num_sources"), std::string::npos);
  std::vector<StudyProvider> none;
  Sequence no_scans = RoadFrames();
  no_scans.scans.clear();
  no_scans.source = "scanless";
  try {
    RunSeedStudy(no_scans, none, TinyStudy());
    ADD_FAILURE() << "no error without scans";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("scanless"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace urbanmvs::studies
