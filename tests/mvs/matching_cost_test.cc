// The per-pixel cost against exact ground truth: the true plane must match better than a wrong
// depth.
#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "frame_view_builder.h"
#include "impl/patch_match_impl.h"
#include "urbanmvs/sim/synthetic_street.h"

namespace urbanmvs::mvs {
namespace {

sim::SyntheticStreet GreyStreet(int width, int height, int frames) {
  sim::SyntheticStreetOptions so;
  so.width = width;
  so.height = height;
  so.num_frames = frames;
  so.render_lidar = false;
  so.render_right = false;
  so.color = false;
  return sim::GenerateStreet(so);
}

// Frame `s` of the street as a source of `ref`: its intrinsics and the transform into it.
internal::SourceLink LinkTo(const Frame& ref, const Frame& src, int s) {
  internal::SourceLink link;
  link.frame = s;
  link.K = internal::ToIntrinsics(src.camera);
  const Pose T = src.T_world_camera.inverse() * ref.T_world_camera;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) link.T_src_ref.R.m[3 * i + j] = T.linear()(i, j);
  link.T_src_ref.t = {float(T.translation().x()), float(T.translation().y()),
                      float(T.translation().z())};
  return link;
}

TEST(MatchingCost, TruePlaneMatches) {
  const int width = 320, height = 96;
  const sim::SyntheticStreet street = GreyStreet(width, height, 3);
  internal::LevelTask task;
  const Frame& ref = street.sequence.frames[1];
  task.K = internal::ToIntrinsics(ref.camera);
  task.min_depth = 1;
  task.max_depth = 80;
  internal::FrameViewParts parts;
  parts.ref_image = ref.image.data();
  parts.ref_pitch = ref.camera.width;
  for (int s : {0, 2}) {
    const Frame& src = street.sequence.frames[s];
    task.sources.push_back(LinkTo(ref, src, s));
    internal::SourceParts sp;
    sp.image = src.image.data();
    sp.pitch = src.camera.width;
    parts.sources.push_back(sp);
  }
  const impl::FrameView view = internal::BuildFrameView(task, parts);
  double sum_true = 0, sum_wrong = 0;
  int n = 0, better = 0;
  impl::RefPatch patch;
  for (int y = 10; y < height - 10; y += 3) {
    for (int x = 10; x < width - 10; x += 3) {
      const float d = street.depth[1](x, y);
      if (!(d > 0)) continue;
      const auto lab = static_cast<sim::Label>(street.labels[1](x, y));
      if (lab != sim::Label::kFacade) continue;
      if (std::abs(street.normal[1](x, y, 2)) > 0.5) continue;  // street-side facades (parallax)
      impl::BuildRefPatch(view, x, y, patch);
      if (patch.var < 20) continue;
      const impl::Plane truth{street.normal[1](x, y, 0), street.normal[1](x, y, 1),
                              street.normal[1](x, y, 2), d};
      impl::Plane wrong = truth;
      wrong.depth = d * 1.1f;
      float c_true = 0, c_wrong = 0;
      for (int i = 0; i < 2; ++i) {
        c_true += impl::MatchingCost(view, patch, view.src[i], x, y, truth);
        c_wrong += impl::MatchingCost(view, patch, view.src[i], x, y, wrong);
      }
      sum_true += c_true / 2;
      sum_wrong += c_wrong / 2;
      better += c_true < c_wrong;
      ++n;
    }
  }
  std::printf("facade pixels %d: mean cost true %.3f, +10%% depth %.3f, true better in %.1f%%\n", n,
              sum_true / n, sum_wrong / n, 100.0 * better / n);
  // The rendered views agree to an NCC of ~0.8-0.85 on these grazing facades (bilateral weights
  // keep few samples); the true plane must still win clearly.
  EXPECT_LT(sum_true / n, 0.25);
  EXPECT_LT(sum_true / n, 0.7 * sum_wrong / n);
  EXPECT_GT(better, 0.85 * n);
}

// Clamp-to-edge bilinear reads: the usual formula inside, the edge texel beyond it, and a finite
// value for any coordinate (huge, infinite, NaN).
TEST(ImageSampler, BilinearClampsToTheEdge) {
  const int w = 5, h = 4;
  std::vector<uint8_t> img(w * h);
  for (int i = 0; i < w * h; ++i) img[i] = static_cast<uint8_t>(17 * i % 251);
  const impl::ImageSampler s{img.data(), w, h, w};
  auto at = [&](int x, int y) { return static_cast<float>(img[y * w + x]); };
  const float a = 0.25f, b = 0.75f;
  const float inside =
      (1 - b) * ((1 - a) * at(1, 2) + a * at(2, 2)) + b * ((1 - a) * at(1, 3) + a * at(2, 3));
  EXPECT_EQ(s.Bilinear(1.25f, 2.75f), inside);
  EXPECT_FLOAT_EQ(s.Bilinear(-7.f, 0.f), at(0, 0));
  EXPECT_FLOAT_EQ(s.Bilinear(1e30f, 1.f), at(w - 1, 1));
  EXPECT_FLOAT_EQ(s.Bilinear(2.f, -std::numeric_limits<float>::infinity()), at(2, 0));
  EXPECT_FLOAT_EQ(s.Bilinear(w - 0.5f, h - 0.5f), at(w - 1, h - 1));
  EXPECT_FLOAT_EQ(s.Bilinear(std::nanf(""), 0.f), at(w - 1, 0));  // NaN takes the far edge
  EXPECT_TRUE(std::isfinite(s.Bilinear(std::nanf(""), std::nanf(""))));
}

// The CPU reads the sources' float copies (its window loops vectorize over them); the costs must
// be those of the bytes, bit for bit, for any hypothesis.
TEST(MatchingCost, FloatCopyGivesTheSameCosts) {
  const int width = 160, height = 48;
  const sim::SyntheticStreet street = GreyStreet(width, height, 2);
  internal::LevelTask task;
  const Frame& ref = street.sequence.frames[1];
  const Frame& src = street.sequence.frames[0];
  task.K = internal::ToIntrinsics(ref.camera);
  task.min_depth = 1;
  task.max_depth = 80;
  task.sources.push_back(LinkTo(ref, src, 0));
  const std::vector<float> values(src.image.data(), src.image.data() + src.image.size());
  internal::FrameViewParts parts;
  parts.ref_image = ref.image.data();
  parts.ref_pitch = ref.camera.width;
  internal::SourceParts sp;
  sp.image = src.image.data();
  sp.pitch = src.camera.width;
  parts.sources.push_back(sp);
  const impl::FrameView bytes = internal::BuildFrameView(task, parts);
  parts.sources[0].values = values.data();
  const impl::FrameView floats = internal::BuildFrameView(task, parts);
  impl::RefPatch patch;
  int compared = 0;
  for (int y = 0; y < height; y += 2) {
    for (int x = 0; x < width; x += 3) {
      impl::BuildRefPatch(bytes, x, y, patch);
      for (int j = 0; j < 8; ++j) {
        // Planes from fronto-parallel to steep, near to far: samples land inside the image,
        // across its border and far outside it.
        const float nx = 0.3f * std::sin(float(j + x)), ny = 0.3f * std::cos(float(j * y));
        const hd::Vec3f n = hd::Normalized(hd::Vec3f{nx, ny, -1.f});
        const impl::Plane h = impl::MakePlane(n, 1.5f * std::pow(1.8f, float(j)));
        const float cb = impl::MatchingCost(bytes, patch, bytes.src[0], x, y, h);
        const float cf = impl::MatchingCost(floats, patch, floats.src[0], x, y, h);
        ASSERT_EQ(cb, cf) << "pixel " << x << "," << y << " plane " << j;
        compared += cb < impl::kMaxCost;
      }
    }
  }
  EXPECT_GT(compared, 1000);
}

}  // namespace
}  // namespace urbanmvs::mvs
