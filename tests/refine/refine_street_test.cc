// The refiner on the synthetic street (sdk/sim): ground-truth depth with per-pixel noise whose
// level sets the confidence, plus outliers, refined against the street's exact depth and normals.
// Sky pixels have no estimate and stay so.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "synthetic_scene.h"
#include "urbanmvs/refine/graph_refiner.h"
#include "urbanmvs/sim/synthetic_street.h"

namespace urbanmvs::refine {
namespace {

struct Errors {
  double abs_rel = 0, rmse = 0;
  int pixels = 0;
};

Errors Score(const ImageF& depth, const ImageF& gt) {
  Errors e;
  for (size_t i = 0; i < gt.num_pixels(); ++i) {
    const float t = gt.data()[i];
    if (!(t > 0.f)) continue;
    const double d = depth.data()[i];
    e.abs_rel += std::abs(d - t) / t;
    e.rmse += (d - t) * (d - t);
    ++e.pixels;
  }
  e.abs_rel /= e.pixels;
  e.rmse = std::sqrt(e.rmse / e.pixels);
  return e;
}

TEST(RefineStreet, NoisyGroundTruthIsRefined) {
  sim::SyntheticStreetOptions so;
  so.width = 320;
  so.height = 96;
  so.num_frames = 1;
  so.render_right = false;
  so.render_lidar = false;
  so.keypoints_per_frame = 0;
  const sim::SyntheticStreet street = sim::GenerateStreet(so);
  const ImageF& gt = street.depth[0];
  const ImageU8 grey = ToGrey(street.sequence.frames[0].image);

  // Per pixel a noise level in 0.5-5 % with cost 10 x the level (confidence 0.95-0.5), and 10 %
  // outliers (uniform in 2-60 m, cost 0.8-1, random normals).
  std::mt19937 rng(11);
  std::normal_distribution<float> gauss;
  std::uniform_real_distribution<float> uniform(0.f, 1.f);
  ImageF depth(so.width, so.height), normal(so.width, so.height, 3), cost(so.width, so.height);
  int sky = 0;
  for (int y = 0; y < so.height; ++y) {
    for (int x = 0; x < so.width; ++x) {
      if (!(gt(x, y) > 0.f)) {
        ++sky;
        depth(x, y) = 0.f;
        normal(x, y, 2) = -1.f;
        cost(x, y) = 2.f;
        continue;
      }
      float n[3] = {street.normal[0](x, y, 0), street.normal[0](x, y, 1),
                    street.normal[0](x, y, 2)};
      if (uniform(rng) < 0.1f) {
        depth(x, y) = 2.f + 58.f * uniform(rng);
        cost(x, y) = 0.8f + 0.2f * uniform(rng);
        n[0] = gauss(rng);
        n[1] = gauss(rng);
        n[2] = -std::abs(gauss(rng)) - 0.3f;
      } else {
        const float level = 0.005f + 0.045f * uniform(rng);
        depth(x, y) = gt(x, y) * (1.f + level * gauss(rng));
        cost(x, y) = 10.f * level;
        for (float& c : n) c += 0.05f * gauss(rng);
      }
      const float len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      for (int c = 0; c < 3; ++c) normal(x, y, c) = n[c] / len;
    }
  }
  const Errors input = Score(depth, gt);
  const Errors median = Score(testing::Median5x5(depth), gt);

  RefinerOptions options;
  options.report_energy = true;
  GraphRefiner refiner(options);
  mvs::LevelMaps maps;
  maps.camera = street.sequence.frames[0].camera;
  maps.image = &grey;
  maps.depth = &depth;
  maps.normal = &normal;
  maps.cost = &cost;
  maps.min_depth = 1.f;
  maps.max_depth = 80.f;
  const RefineReport report = refiner.RefineWithReport(maps);
  const Errors refined = Score(depth, gt);
  // Normals against the truth, on pixels with valid truth.
  double angle_sum = 0;
  for (int y = 0; y < so.height; ++y) {
    for (int x = 0; x < so.width; ++x) {
      if (gt(x, y) > 0.f)
        angle_sum += testing::AngleDeg(&normal(x, y, 0), &street.normal[0](x, y, 0));
    }
  }
  const double mean_angle = angle_sum / refined.pixels;
  std::printf(
      "street %dx%d (%d sky pixels): abs rel / rmse: input %.4f / %.3f m, 5x5 median %.4f / %.3f "
      "m, "
      "refined %.4f / %.3f m; normals %.2f deg mean; energy %.5f -> %.5f\n",
      so.width, so.height, sky, input.abs_rel, input.rmse, median.abs_rel, median.rmse,
      refined.abs_rel, refined.rmse, mean_angle, report.initial_energy, report.final_energy);
  EXPECT_GT(sky, 0);
  EXPECT_EQ(report.nodes, so.width * so.height - sky);
  for (size_t i = 0; i < gt.num_pixels(); ++i) {
    if (!(gt.data()[i] > 0.f)) {
      ASSERT_EQ(depth.data()[i], 0.f);  // no estimate in, none out
    }
  }
  // The median is a strong baseline on Gaussian noise; the refiner's remaining errors are thin
  // poles and the small far objects at the end of the street (1-2 pixels wide at this size).
  EXPECT_LT(refined.abs_rel, 0.75 * median.abs_rel);
  EXPECT_LT(refined.rmse, 0.95 * median.rmse);
  EXPECT_LT(refined.abs_rel, 0.2 * input.abs_rel);
  EXPECT_LT(refined.rmse, 0.2 * input.rmse);
  EXPECT_LT(mean_angle, 6.0);
}

}  // namespace
}  // namespace urbanmvs::refine
