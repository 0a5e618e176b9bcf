// Stereo seeds on the synthetic pair: depth within a bound of the exact depth, left-right check,
// rig checks.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "sensor_street.h"
#include "urbanmvs/core/error.h"
#include "urbanmvs/sensors/stereo_provider.h"

namespace urbanmvs::sensors {
namespace {

using testing::SensorStreet;

TEST(Stereo, DepthOfTheSyntheticPairIsWithinBounds) {
  const sim::SyntheticStreet& street = SensorStreet();
  const int f = 3;
  const StereoDepth s =
      ComputeStereoDepth(street.sequence.frames[f], street.sequence.right_frames[f]);
  EXPECT_NEAR(s.baseline, 0.54, 1e-9);
  std::vector<double> errors, disparity_errors;
  int gt_pixels = 0;
  const double fb = street.sequence.frames[f].camera.fx * s.baseline;
  for (int y = 0; y < 96; ++y) {
    for (int x = 0; x < 320; ++x) {
      const float gt = street.depth[f](x, y);
      gt_pixels += gt > 0;
      if (!(s.depth(x, y) > 0) || !(gt > 0)) continue;
      errors.push_back(std::abs(s.depth(x, y) - gt) / gt);
      disparity_errors.push_back(std::abs(s.disparity(x, y) - fb / gt));
      EXPECT_GE(s.confidence(x, y), 0.5f);
      EXPECT_LE(s.confidence(x, y), 1.f);
    }
  }
  std::sort(errors.begin(), errors.end());
  std::sort(disparity_errors.begin(), disparity_errors.end());
  const double median = errors[errors.size() / 2];
  const double median_disparity = disparity_errors[disparity_errors.size() / 2];
  const double bad2 =
      static_cast<double>(disparity_errors.end() -
                          std::upper_bound(disparity_errors.begin(), disparity_errors.end(), 2.0)) /
      disparity_errors.size();
  std::printf(
      "stereo: %zu of %d pixels, median depth error %.4f, median disparity error %.3f px, %.3f off "
      "by "
      "more than 2 px, %zu failed the LR check\n",
      errors.size(), gt_pixels, median, median_disparity, bad2, s.num_lr_rejected);
  // At 320 x 96 (f = 186 px, 0.54 m: 10 px of disparity at 10 m) a quarter pixel is 2.5 % of depth
  // at 10 m.
  EXPECT_GT(errors.size(), 0.4 * gt_pixels);
  EXPECT_LT(median_disparity, 0.3);
  EXPECT_LT(bad2, 0.15);
  EXPECT_LT(median, 0.05);
  EXPECT_GT(s.num_lr_rejected, 0u);
}

TEST(Stereo, ProviderSamplesEveryCheckedPixelWithNormals) {
  const sim::SyntheticStreet& street = SensorStreet();
  auto provider = MakeStereoSeedProvider();
  provider->Prepare(street.sequence);
  const SeedResult r = provider->Compute(street.sequence, 3);
  EXPECT_EQ(r.map.NumSeeded(), r.samples.size());
  // Road pixels with a normal: it points up (-y in the camera frame).
  int road = 0, up = 0;
  for (const DepthSample& s : r.samples) {
    if (street.labels[3](static_cast<int>(s.u), static_cast<int>(s.v)) !=
            static_cast<uint8_t>(sim::Label::kRoad) ||
        s.normal.squaredNorm() == 0) {
      continue;
    }
    ++road;
    up += s.normal.y() < -0.8f;
  }
  EXPECT_GT(road, 100);
  EXPECT_GT(up, 0.6 * road);
}

TEST(Stereo, RefusesWhatIsNotARectifiedRig) {
  const sim::SyntheticStreet& street = SensorStreet();
  Frame right = street.sequence.right_frames[2];
  right.T_world_camera.translation() += right.T_world_camera.linear() * Eigen::Vector3d(0, 0.2, 0);
  EXPECT_THROW(ComputeStereoDepth(street.sequence.frames[2], right), InputError);
  right = street.sequence.right_frames[2];
  right.camera.fx *= 1.01;
  EXPECT_THROW(ComputeStereoDepth(street.sequence.frames[2], right), InputError);
  Sequence seq = street.sequence;
  seq.right_frames.clear();
  auto provider = MakeStereoSeedProvider();
  EXPECT_THROW(provider->Prepare(seq), InputError);
  StereoSeedOptions bad;
  bad.stereo.max_lr_difference = 0;
  EXPECT_THROW(MakeStereoSeedProvider(bad), std::invalid_argument);
}

}  // namespace
}  // namespace urbanmvs::sensors
