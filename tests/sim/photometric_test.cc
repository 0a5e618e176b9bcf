// Photometric consistency of the rendered frames: what patch matching relies on.
#include <gtest/gtest.h>

#include <cmath>

#include "street_fixture.h"
#include "urbanmvs/sim/synthetic_street.h"

namespace urbanmvs::sim {
namespace {

using testing::GreyFloat;
using testing::Ncc;
using testing::SampleBilinear;
using testing::SmallStreet;

constexpr int kRadius = 3;              // 7 x 7 windows
constexpr double kMinTextureStd = 4.0;  // grey levels: a window with less is "untextured"

bool IsTexturedLabel(uint8_t label) {
  return label == static_cast<uint8_t>(Label::kFacade) ||
         label == static_cast<uint8_t>(Label::kRoad);
}

// Warps `source` into `reference` with the reference's exact depth and compares 7 x 7 windows of
// textured, unoccluded pixels. Returns the mean NCC and the number of windows.
std::pair<double, int> WarpNcc(const SyntheticStreet& street, const Frame& reference,
                               const ImageF& depth, const ImageU8& labels, const Frame& source) {
  const PinholeCamera& cam = reference.camera;
  const ImageF ref = GreyFloat(reference.image), src = GreyFloat(source.image);
  const Pose T_src_ref = source.T_world_camera.inverse() * reference.T_world_camera;
  const Eigen::Vector3d source_centre = source.T_world_camera.translation();

  // Per reference pixel: the warped source intensity, or NaN when it is not comparable (sky,
  // outside the source image, occluded in the source).
  ImageF warped(cam.width, cam.height, 1, std::nanf(""));
  for (int y = 0; y < cam.height; ++y) {
    for (int x = 0; x < cam.width; ++x) {
      if (depth(x, y) <= 0) continue;
      const Eigen::Vector3d X_ref = cam.Unproject(x, y, depth(x, y));
      const Eigen::Vector3d X_src = T_src_ref * X_ref;
      if (X_src.z() <= 0.1) continue;
      const Eigen::Vector2d uv = source.camera.Project(X_src);
      float value;
      if (!SampleBilinear(src, uv.x(), uv.y(), &value)) continue;
      const Eigen::Vector3d X_world = reference.T_world_camera * X_ref;
      const Eigen::Vector3d to_point = X_world - source_centre;
      SurfaceHit blocker;
      if (street.scene.Intersect(source_centre, to_point.normalized(), to_point.norm() - 1e-3,
                                 &blocker)) {
        continue;  // occluded in the source view
      }
      warped(x, y) = value;
    }
  }
  double sum = 0;
  int count = 0;
  std::vector<double> a, b;
  for (int y = kRadius; y < cam.height - kRadius; ++y) {
    for (int x = kRadius; x < cam.width - kRadius; ++x) {
      if (!IsTexturedLabel(labels(x, y))) continue;
      a.clear();
      b.clear();
      bool valid = true;
      for (int dy = -kRadius; dy <= kRadius && valid; ++dy) {
        for (int dx = -kRadius; dx <= kRadius; ++dx) {
          const float w = warped(x + dx, y + dy);
          if (std::isnan(w)) {
            valid = false;
            break;
          }
          a.push_back(ref(x + dx, y + dy));
          b.push_back(w);
        }
      }
      if (!valid) continue;
      double mean = 0, var = 0;
      for (double v : a) mean += v;
      mean /= a.size();
      for (double v : a) var += (v - mean) * (v - mean);
      if (std::sqrt(var / a.size()) < kMinTextureStd) continue;
      sum += Ncc(a, b);
      ++count;
    }
  }
  return {count > 0 ? sum / count : 0.0, count};
}

TEST(Photometric, NextFrameWarpedWithTheTrueDepthMatches) {
  const SyntheticStreet& street = SmallStreet();
  const Sequence& seq = street.sequence;
  ASSERT_EQ(seq.size(), 10);
  for (int k = 0; k + 1 < seq.size(); ++k) {
    const auto [ncc, count] =
        WarpNcc(street, seq.frames[k], street.depth[k], street.labels[k], seq.frames[k + 1]);
    EXPECT_GT(count, 5000) << "frame " << k;  // of 29,000 pixels
    EXPECT_GE(ncc, 0.9) << "frame " << k << " (" << count << " windows)";
  }
}

TEST(Photometric, StereoPartnerWarpedWithTheTrueDepthMatches) {
  const SyntheticStreet& street = SmallStreet();
  const Sequence& seq = street.sequence;
  ASSERT_EQ(seq.right_frames.size(), 10u);
  for (int k : {0, 5, 9}) {
    const auto [ncc, count] =
        WarpNcc(street, seq.frames[k], street.depth[k], street.labels[k], seq.right_frames[k]);
    EXPECT_GT(count, 5000) << "frame " << k;
    EXPECT_GE(ncc, 0.9) << "frame " << k << " (" << count << " windows)";
  }
}

TEST(Photometric, WeavingMotionStaysConsistent) {
  const SyntheticStreet& street = testing::WeavingStreet();
  const Sequence& seq = street.sequence;
  for (int k = 0; k + 1 < seq.size(); ++k) {
    const auto [ncc, count] =
        WarpNcc(street, seq.frames[k], street.depth[k], street.labels[k], seq.frames[k + 1]);
    EXPECT_GT(count, 5000) << "frame " << k;
    EXPECT_GE(ncc, 0.9) << "frame " << k;
  }
}

// Why the generator supersamples: one sample per pixel aliases at silhouettes and hard texture
// edges, and the aliasing differs between views.
TEST(Photometric, SupersamplingRaisesTheNcc) {
  const SyntheticStreet& street = SmallStreet();
  const Sequence& seq = street.sequence;
  auto ncc_with = [&](int supersampling) {
    Frame a = seq.frames[3], b = seq.frames[4];
    RenderOptions options = StreetRenderOptions(street.options, 3, 0);
    options.supersampling = supersampling;
    a.image = RenderView(street.scene, a.camera, a.T_world_camera, options).image;
    options = StreetRenderOptions(street.options, 4, 0);
    options.supersampling = supersampling;
    b.image = RenderView(street.scene, b.camera, b.T_world_camera, options).image;
    return WarpNcc(street, a, street.depth[3], street.labels[3], b).first;
  };
  const double one = ncc_with(1), three = ncc_with(3);
  EXPECT_GE(three, 0.95);
  EXPECT_LT(one, three - 0.03);
}

// Supersampling at s x s must equal rendering s times larger with one sample per pixel and block
// averaging: the sample positions coincide (PinholeCamera::Resized's pixel-centre convention), and
// so do the texture footprints when the filter width is given in the same (coarse) pixels.
TEST(Photometric, SupersamplingEqualsRenderingLargerAndDownsampling) {
  const SyntheticStreet& street = SmallStreet();
  const Frame& frame = street.sequence.frames[2];
  RenderOptions fine_options;
  fine_options.supersampling = 1;
  fine_options.texture_filter_width = 2.0;  // two fine pixels = one coarse pixel
  fine_options.color = false;
  const PinholeCamera fine_camera = frame.camera.Resized(640, 192);
  const ImageU8 fine =
      RenderView(street.scene, fine_camera, frame.T_world_camera, fine_options).image;
  RenderOptions coarse_options = fine_options;
  coarse_options.supersampling = 2;
  coarse_options.texture_filter_width = 1.0;
  const ImageU8 coarse =
      RenderView(street.scene, frame.camera, frame.T_world_camera, coarse_options).image;
  const ImageU8 down = Downsample2x(fine);
  ASSERT_TRUE(down.SameShape(coarse));
  int max_difference = 0;
  for (size_t i = 0; i < down.size(); ++i) {
    max_difference =
        std::max(max_difference, std::abs(int(down.data()[i]) - int(coarse.data()[i])));
  }
  EXPECT_LE(max_difference, 1);  // rounding in the two paths
}

// The deliberately textureless patches are flat: with no image noise every 7 x 7 window fully
// inside one has a standard deviation below half a grey level; with noise sigma it is about sigma.
TEST(Photometric, TexturelessPatchesHaveNearZeroVariance) {
  SyntheticStreetOptions options = testing::SmallStreetOptions();
  options.num_frames = 1;
  options.render_right = false;
  options.render_lidar = false;
  options.keypoints_per_frame = 0;
  for (double sigma : {0.0, 2.0}) {
    options.image_noise_sigma = sigma;
    const SyntheticStreet street = GenerateStreet(options);
    const ImageF grey = GreyFloat(street.sequence.frames[0].image);
    const ImageU8& labels = street.labels[0];
    for (Label label : {Label::kRoadTextureless, Label::kWallTextureless, Label::kFacade}) {
      double sum_std = 0, max_std = 0;
      int windows = 0;
      for (int y = kRadius; y < grey.height() - kRadius; ++y) {
        for (int x = kRadius; x < grey.width() - kRadius; ++x) {
          // Labels are those of the pixel centres: one more pixel of margin keeps mixed border
          // pixels out.
          bool inside = true;
          for (int dy = -kRadius - 1; dy <= kRadius + 1 && inside; ++dy) {
            for (int dx = -kRadius - 1; dx <= kRadius + 1 && inside; ++dx) {
              inside = labels.InBounds(x + dx, y + dy) &&
                       labels(x + dx, y + dy) == static_cast<uint8_t>(label);
            }
          }
          if (!inside) continue;
          double s = 0, s2 = 0;
          for (int dy = -kRadius; dy <= kRadius; ++dy) {
            for (int dx = -kRadius; dx <= kRadius; ++dx) {
              s += grey(x + dx, y + dy);
              s2 += grey(x + dx, y + dy) * grey(x + dx, y + dy);
            }
          }
          const double n = (2 * kRadius + 1) * (2 * kRadius + 1);
          const double std_dev = std::sqrt(std::max(0.0, s2 / n - (s / n) * (s / n)));
          sum_std += std_dev;
          max_std = std::max(max_std, std_dev);
          ++windows;
        }
      }
      ASSERT_GT(windows, 100) << ToString(label);
      const double mean_std = sum_std / windows;
      if (label == Label::kFacade) {
        EXPECT_GT(mean_std, 10.0) << "textured facades, sigma " << sigma;
      } else if (sigma == 0) {
        EXPECT_LT(max_std, 0.5) << ToString(label);
      } else {
        // ToGrey rounds the RGB noise's luma; its sigma is about sqrt(0.299^2 + 0.587^2 + 0.114^2)
        // = 0.67 of the per-channel sigma.
        EXPECT_NEAR(mean_std, 0.67 * sigma, 0.25 * sigma) << ToString(label);
      }
    }
  }
}

}  // namespace
}  // namespace urbanmvs::sim
