// SLAM-like keypoints: where they are, how they are observed and how noisy they are.
#include <gtest/gtest.h>

#include <cmath>

#include "street_fixture.h"
#include "urbanmvs/core/error.h"
#include "urbanmvs/sim/synthetic_street.h"

namespace urbanmvs::sim {
namespace {

using testing::GreyFloat;
using testing::SmallStreet;

double Gradient(const ImageF& grey, int x, int y) {
  const double gx = 0.5 * (grey(x + 1, y) - grey(x - 1, y));
  const double gy = 0.5 * (grey(x, y + 1) - grey(x, y - 1));
  return std::hypot(gx, gy);
}

TEST(Keypoints, LieOnTexture) {
  const SyntheticStreet& street = SmallStreet();
  ASSERT_FALSE(street.keypoints.empty());
  const int num_frames = street.sequence.size();
  std::vector<double> at_keypoints(num_frames, 0), overall(num_frames, 0);
  std::vector<int> counts(num_frames, 0);
  for (int k = 0; k < num_frames; ++k) {
    const ImageF grey = GreyFloat(street.sequence.frames[k].image);
    int n = 0;
    for (int y = 1; y + 1 < grey.height(); ++y) {
      for (int x = 1; x + 1 < grey.width(); ++x) {
        overall[k] += Gradient(grey, x, y);
        ++n;
      }
    }
    overall[k] /= n;
  }
  int on_textureless_interior = 0;
  for (const SimKeypoint& kp : street.keypoints) {
    const Frame& frame = street.sequence.frames[kp.anchor_frame];
    // The true point projects exactly onto the detection's pixel centre.
    const Eigen::Vector2d uv =
        frame.camera.Project(frame.T_world_camera.inverse() * kp.true_position);
    const int x = static_cast<int>(std::lround(uv.x())), y = static_cast<int>(std::lround(uv.y()));
    ASSERT_NEAR(uv.x(), x, 1e-6);
    ASSERT_NEAR(uv.y(), y, 1e-6);
    const ImageF grey = GreyFloat(frame.image);  // (small images: recomputing is cheap)
    at_keypoints[kp.anchor_frame] += Gradient(grey, x, y);
    ++counts[kp.anchor_frame];
    const ImageU8& labels = street.labels[kp.anchor_frame];
    const uint8_t label = labels(x, y);
    EXPECT_NE(label, static_cast<uint8_t>(Label::kSky));
    if (label == static_cast<uint8_t>(Label::kRoadTextureless) ||
        label == static_cast<uint8_t>(Label::kWallTextureless)) {
      // On a plain patch only at its border: another label within two pixels.
      bool border = false;
      for (int dy = -2; dy <= 2; ++dy) {
        for (int dx = -2; dx <= 2; ++dx) {
          border = border || !labels.InBounds(x + dx, y + dy) || labels(x + dx, y + dy) != label;
        }
      }
      on_textureless_interior += !border;
    }
  }
  for (int k = 0; k < num_frames; ++k) {
    ASSERT_GT(counts[k], 100) << "frame " << k;
    EXPECT_LE(counts[k], street.options.keypoints_per_frame) << "frame " << k;
    EXPECT_GT(at_keypoints[k] / counts[k], 3.0 * overall[k]) << "frame " << k;
  }
  EXPECT_EQ(on_textureless_interior, 0);
}

TEST(Keypoints, ObservationsAreTracksOfVisibleProjections) {
  const SyntheticStreet& street = SmallStreet();
  const SyntheticStreetOptions& o = street.options;
  int long_tracks = 0, depth_checked = 0;
  for (const SimKeypoint& kp : street.keypoints) {
    ASSERT_GE(static_cast<int>(kp.observations.size()), o.keypoint_min_observations);
    bool has_anchor = false;
    const Frame& anchor = street.sequence.frames[kp.anchor_frame];
    const Eigen::Vector2d anchor_uv =
        anchor.camera.Project(anchor.T_world_camera.inverse() * kp.true_position);
    const uint8_t anchor_label = street.labels[kp.anchor_frame](
        static_cast<int>(std::lround(anchor_uv.x())), static_cast<int>(std::lround(anchor_uv.y())));
    for (size_t i = 0; i < kp.observations.size(); ++i) {
      const SimObservation& obs = kp.observations[i];
      if (i > 0) {
        ASSERT_LT(kp.observations[i - 1].frame, obs.frame);
      }
      ASSERT_LE(std::abs(obs.frame - kp.anchor_frame), o.keypoint_track_frames);
      has_anchor = has_anchor || obs.frame == kp.anchor_frame;
      const Frame& frame = street.sequence.frames[obs.frame];
      const Eigen::Vector3d p = frame.T_world_camera.inverse() * kp.true_position;
      ASSERT_GT(p.z(), 0);
      const Eigen::Vector2d uv = frame.camera.Project(p);
      EXPECT_TRUE(frame.camera.InImage(uv.x(), uv.y()));
      // Visible: nothing between the camera and the point.
      const Eigen::Vector3d origin = frame.T_world_camera.translation();
      const Eigen::Vector3d to_point = kp.true_position - origin;
      SurfaceHit blocker;
      EXPECT_FALSE(
          street.scene.Intersect(origin, to_point.normalized(), 0.999 * to_point.norm(), &blocker));
      // And on surfaces wider than a pixel, the ground-truth depth shows it near the projection.
      // (Far poles are thinner than a pixel: the pixel-centre rays of the depth map may all pass
      // beside them.)
      if (anchor_label == static_cast<uint8_t>(Label::kPole)) continue;
      const int x = static_cast<int>(std::lround(uv.x())),
                y = static_cast<int>(std::lround(uv.y()));
      float nearest = 1e9f;
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          if (street.depth[obs.frame].InBounds(x + dx, y + dy)) {
            nearest =
                std::min(nearest, std::abs(street.depth[obs.frame](x + dx, y + dy) - float(p.z())));
          }
        }
      }
      EXPECT_LT(nearest, 0.1 * p.z());
      ++depth_checked;
    }
    EXPECT_TRUE(has_anchor);
    long_tracks += kp.observations.size() >= 4;
  }
  EXPECT_GT(long_tracks, static_cast<int>(street.keypoints.size()) / 2);
  EXPECT_GT(depth_checked, 5000);
}

// Re-drawn with strong noise so the statistics are clear: relative depth error of inliers ~ N(0,
// sigma_d), outliers off by >= 20 %, pixel noise ~ N(0, sigma_p) per axis.
TEST(Keypoints, NoiseStatisticsAsRequested) {
  const SyntheticStreet& street = SmallStreet();
  SyntheticStreetOptions o = street.options;
  o.keypoint_depth_noise = 0.05;
  o.keypoint_pixel_noise = 1.0;
  o.keypoint_outlier_fraction = 0.2;
  const std::vector<SimKeypoint> keypoints =
      DetectKeypoints(o, street.scene, street.sequence, street.depth);
  ASSERT_GT(keypoints.size(), 1500u);
  double sum = 0, sum2 = 0, pixel_sum2 = 0;
  int inliers = 0, outliers = 0, pixels = 0, small_outlier_errors = 0;
  for (const SimKeypoint& kp : keypoints) {
    const Frame& anchor = street.sequence.frames[kp.anchor_frame];
    const Pose T_cw = anchor.T_world_camera.inverse();
    const double relative = (T_cw * kp.position).z() / (T_cw * kp.true_position).z() - 1.0;
    if (kp.outlier) {
      ++outliers;
      small_outlier_errors += std::abs(relative) < 0.2 - 1e-9;
    } else {
      ++inliers;
      sum += relative;
      sum2 += relative * relative;
    }
    for (const SimObservation& obs : kp.observations) {
      const Frame& frame = street.sequence.frames[obs.frame];
      const Eigen::Vector2d error =
          obs.pixel - frame.camera.Project(frame.T_world_camera.inverse() * kp.true_position);
      pixel_sum2 += error.squaredNorm();
      pixels += 2;
    }
  }
  const int n = inliers + outliers;
  const double fraction = double(outliers) / n;
  EXPECT_NEAR(fraction, 0.2, 4 * std::sqrt(0.2 * 0.8 / n));
  EXPECT_EQ(small_outlier_errors, 0);
  const double mean = sum / inliers, std_dev = std::sqrt(sum2 / inliers - mean * mean);
  EXPECT_NEAR(mean, 0.0, 4 * 0.05 / std::sqrt(inliers));
  EXPECT_NEAR(std_dev, 0.05, 0.1 * 0.05);
  EXPECT_NEAR(std::sqrt(pixel_sum2 / pixels), 1.0, 0.05);

  // The anchor observation and the reported position agree: SLAM's point reprojects onto its
  // measurement.
  for (const SimKeypoint& kp : keypoints) {
    const Frame& anchor = street.sequence.frames[kp.anchor_frame];
    for (const SimObservation& obs : kp.observations) {
      if (obs.frame != kp.anchor_frame) continue;
      const Eigen::Vector2d uv =
          anchor.camera.Project(anchor.T_world_camera.inverse() * kp.position);
      EXPECT_NEAR((uv - obs.pixel).norm(), 0.0, 1e-6);
    }
  }
}

TEST(Keypoints, NoneWhenDisabled) {
  const SyntheticStreet& street = SmallStreet();
  SyntheticStreetOptions o = street.options;
  o.keypoints_per_frame = 0;
  EXPECT_TRUE(DetectKeypoints(o, street.scene, street.sequence, street.depth).empty());
  o.keypoints_per_frame = 20;
  const auto few = DetectKeypoints(o, street.scene, street.sequence, street.depth);
  EXPECT_LE(few.size(), 20u * street.sequence.size());
  EXPECT_GE(few.size(), 15u * street.sequence.size());
}

TEST(Keypoints, MismatchedInputIsAnError) {
  const SyntheticStreet& street = SmallStreet();
  std::vector<ImageF> depth = street.depth;
  depth.pop_back();
  try {
    DetectKeypoints(street.options, street.scene, street.sequence, depth);
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_EQ(e.problem(), "9 depth maps for 10 frames");
  }
  depth = street.depth;
  depth[4] = ImageF(10, 10);
  EXPECT_THROW(DetectKeypoints(street.options, street.scene, street.sequence, depth), InputError);
}

}  // namespace
}  // namespace urbanmvs::sim
