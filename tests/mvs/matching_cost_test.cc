// The per-pixel cost against exact ground truth: the true plane must match better than a wrong
// depth.
#include <gtest/gtest.h>

#include "frame_view_builder.h"
#include "impl/patch_match_impl.h"
#include "urbanmvs/sim/synthetic_street.h"

namespace urbanmvs::mvs {
namespace {

TEST(MatchingCost, TruePlaneMatches) {
  sim::SyntheticStreetOptions so;
  so.width = 320;
  so.height = 96;
  so.num_frames = 3;
  so.render_lidar = false;
  so.render_right = false;
  so.color = false;
  const sim::SyntheticStreet street = sim::GenerateStreet(so);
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
    internal::SourceLink link;
    link.frame = s;
    link.K = internal::ToIntrinsics(src.camera);
    const Pose T = src.T_world_camera.inverse() * ref.T_world_camera;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) link.T_src_ref.R.m[3 * i + j] = T.linear()(i, j);
    link.T_src_ref.t = {float(T.translation().x()), float(T.translation().y()),
                        float(T.translation().z())};
    task.sources.push_back(link);
    internal::SourceParts sp;
    sp.image = src.image.data();
    sp.pitch = src.camera.width;
    parts.sources.push_back(sp);
  }
  const impl::FrameView view = internal::BuildFrameView(task, parts);
  double sum_true = 0, sum_wrong = 0;
  int n = 0, better = 0;
  impl::RefPatch patch;
  for (int y = 10; y < so.height - 10; y += 3) {
    for (int x = 10; x < so.width - 10; x += 3) {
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

}  // namespace
}  // namespace urbanmvs::mvs
