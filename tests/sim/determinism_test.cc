// Everything is a function of the options (the seed included), not of threads or run order.
#include <gtest/gtest.h>

#include <cstring>

#include "street_fixture.h"
#include "urbanmvs/sim/synthetic_street.h"

namespace urbanmvs::sim {
namespace {

SyntheticStreetOptions Tiny(uint64_t seed) {
  SyntheticStreetOptions o = testing::SmallStreetOptions();
  o.num_frames = 3;
  o.seed = seed;
  o.lidar_azimuth_step = 1.0;
  return o;
}

template <typename T>
bool SameBytes(const Image<T>& a, const Image<T>& b) {
  return a.SameShape(b) && a.channels() == b.channels() &&
         std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

double FractionDiffering(const ImageU8& a, const ImageU8& b) {
  size_t differing = 0;
  for (size_t i = 0; i < a.size(); ++i) differing += a.data()[i] != b.data()[i];
  return double(differing) / a.size();
}

TEST(Determinism, SameSeedGivesByteIdenticalOutput) {
  const SyntheticStreet a = GenerateStreet(Tiny(7));
  const SyntheticStreet b = GenerateStreet(Tiny(7));
  ASSERT_EQ(a.sequence.size(), 3);
  ASSERT_EQ(b.sequence.size(), 3);
  for (int k = 0; k < 3; ++k) {
    EXPECT_TRUE(SameBytes(a.sequence.frames[k].image, b.sequence.frames[k].image)) << k;
    EXPECT_TRUE(SameBytes(a.sequence.right_frames[k].image, b.sequence.right_frames[k].image)) << k;
    EXPECT_TRUE(SameBytes(a.depth[k], b.depth[k])) << k;
    EXPECT_TRUE(SameBytes(a.normal[k], b.normal[k])) << k;
    EXPECT_TRUE(SameBytes(a.labels[k], b.labels[k])) << k;
    ASSERT_EQ(a.sequence.scans[k].points.size(), b.sequence.scans[k].points.size());
    EXPECT_EQ(std::memcmp(a.sequence.scans[k].points.data(), b.sequence.scans[k].points.data(),
                          a.sequence.scans[k].points.size() * sizeof(Eigen::Vector4f)),
              0);
  }
  ASSERT_EQ(a.keypoints.size(), b.keypoints.size());
  for (size_t i = 0; i < a.keypoints.size(); ++i) {
    EXPECT_EQ(a.keypoints[i].position, b.keypoints[i].position);
    ASSERT_EQ(a.keypoints[i].observations.size(), b.keypoints[i].observations.size());
    for (size_t j = 0; j < a.keypoints[i].observations.size(); ++j) {
      EXPECT_EQ(a.keypoints[i].observations[j].pixel, b.keypoints[i].observations[j].pixel);
    }
  }
}

TEST(Determinism, ThreadCountDoesNotChangeTheOutput) {
  const SyntheticStreet& street = testing::SmallStreet();
  const Frame& frame = street.sequence.frames[4];
  RenderOptions options = StreetRenderOptions(street.options, 4, 0);
  options.num_threads = 1;
  const RenderedView one = RenderView(street.scene, frame.camera, frame.T_world_camera, options);
  options.num_threads = 3;
  const RenderedView three = RenderView(street.scene, frame.camera, frame.T_world_camera, options);
  EXPECT_TRUE(SameBytes(one.image, frame.image));
  EXPECT_TRUE(SameBytes(one.image, three.image));
  EXPECT_TRUE(SameBytes(one.depth, three.depth));
  EXPECT_TRUE(SameBytes(one.depth, street.depth[4]));

  LidarModel model;
  model.azimuth_step = 1.0;
  model.noise_seed = 11;
  model.num_threads = 1;
  const Pose T_world_lidar = frame.T_world_camera * street.sequence.T_camera_lidar;
  const LidarScan s1 = SimulateLidarScan(street.scene, T_world_lidar, model);
  model.num_threads = 4;
  const LidarScan s4 = SimulateLidarScan(street.scene, T_world_lidar, model);
  ASSERT_EQ(s1.points.size(), s4.points.size());
  EXPECT_EQ(
      std::memcmp(s1.points.data(), s4.points.data(), s1.points.size() * sizeof(Eigen::Vector4f)),
      0);
}

TEST(Determinism, DifferentSeedGivesADifferentStreet) {
  const SyntheticStreet a = GenerateStreet(Tiny(7));
  const SyntheticStreet b = GenerateStreet(Tiny(8));
  EXPECT_GT(FractionDiffering(a.sequence.frames[0].image, b.sequence.frames[0].image), 0.5);
  EXPECT_FALSE(SameBytes(a.depth[0], b.depth[0]));
  const auto& la = a.scene.layout().buildings;
  const auto& lb = b.scene.layout().buildings;
  ASSERT_FALSE(la.empty());
  ASSERT_FALSE(lb.empty());
  EXPECT_NE(la[0].max.z(), lb[0].max.z());
  // The poses and intrinsics do not depend on the seed.
  EXPECT_TRUE(a.sequence.frames[2].T_world_camera.isApprox(b.sequence.frames[2].T_world_camera));
}

TEST(Determinism, NoiseIsPerViewAndOnlyNoise) {
  // Frames of the same street differ in their noise, and the noise is what the sigma asks for.
  SyntheticStreetOptions o = Tiny(7);
  o.num_frames = 1;
  o.render_lidar = false;
  o.keypoints_per_frame = 0;
  o.color = false;
  o.image_noise_sigma = 0;
  const SyntheticStreet clean = GenerateStreet(o);
  o.image_noise_sigma = 3.0;
  const SyntheticStreet noisy = GenerateStreet(o);
  const ImageU8& c = clean.sequence.frames[0].image;
  const ImageU8& n = noisy.sequence.frames[0].image;
  double sum2 = 0;
  int count = 0;
  for (size_t i = 0; i < c.size(); ++i) {
    if (c.data()[i] < 10 || c.data()[i] > 245) continue;  // clipping
    const double d = double(n.data()[i]) - c.data()[i];
    sum2 += d * d;
    ++count;
  }
  // Each of the two roundings adds 1/12 grey level^2 of variance.
  EXPECT_NEAR(std::sqrt(sum2 / count), std::sqrt(9.0 + 2.0 / 12), 0.1);
  const ImageU8& right = noisy.sequence.right_frames[0].image;
  EXPECT_GT(FractionDiffering(n, right), 0.5);
  // Right camera stream differs from the left one: the noise of the two views is uncorrelated.
  RenderOptions left_options = StreetRenderOptions(o, 0, 0),
                right_options = StreetRenderOptions(o, 0, 1);
  EXPECT_NE(left_options.noise_seed, right_options.noise_seed);
  EXPECT_NE(StreetRenderOptions(o, 1, 0).noise_seed, left_options.noise_seed);
}

}  // namespace
}  // namespace urbanmvs::sim
