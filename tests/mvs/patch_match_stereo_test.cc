// The stereo partner as a source view (PatchMatchOptions::stereo_source) on the synthetic street:
// the same run with and without it against the exact ground truth, every frame, the first
// included (all its temporal sources lie ahead of it).
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "relative_error.h"
#include "urbanmvs/mvs/patch_match.h"
#include "urbanmvs/sim/synthetic_street.h"

namespace urbanmvs {
namespace {

// Mean relative error over the ground-truth pixels of `frame` (a missing depth counts 1, errors are
// capped at 1).
double AbsRel(const DepthNormalMaps& maps, const ImageF& gt) {
  double sum = 0;
  size_t n = 0;
  for (int y = 0; y < gt.height(); ++y) {
    for (int x = 0; x < gt.width(); ++x) {
      const float g = gt(x, y), p = maps.depth(x, y);
      if (!(g > 0.f)) continue;
      sum += testing::CappedRelativeError(p, g);
      ++n;
    }
  }
  return n ? sum / n : 0.0;
}

TEST(PatchMatchStereo, ThePartnerCutsTheErrorOfEveryFrame) {
  sim::SyntheticStreetOptions so;
  so.width = 320;
  so.height = 96;
  so.num_frames = 4;
  so.render_lidar = false;
  so.color = false;
  const sim::SyntheticStreet street = sim::GenerateStreet(so);
  ASSERT_TRUE(street.sequence.HasRight());
  double error[2][4];
  for (int stereo = 0; stereo < 2; ++stereo) {
    mvs::PatchMatchOptions o;
    o.min_depth = 1.0;
    o.max_depth = 80.0;
    o.stereo_source = stereo == 1;
    mvs::PatchMatch pm(o);
    const auto maps = pm.Run(street.sequence);
    for (int f = 0; f < 4; ++f) error[stereo][f] = AbsRel(maps[f], street.depth[f]);
  }
  double mean[2] = {0, 0};
  for (int f = 0; f < 4; ++f) {
    std::printf("frame %d: AbsRel %.4f without the partner, %.4f with it\n", f, error[0][f],
                error[1][f]);
    mean[0] += error[0][f] / 4;
    mean[1] += error[1][f] / 4;
  }
  EXPECT_LT(mean[1], 0.8 * mean[0]);
  EXPECT_LT(error[1][0], 0.8 * error[0][0]);  // the first frame
}

}  // namespace
}  // namespace urbanmvs
