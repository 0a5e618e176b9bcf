// The refiner behind PatchMatch's `Ref` hook (mvs::LevelRefiner), on the CPU backend: the full
// schedule on the synthetic street with and without it, scored against the exact depth of the inner
// frames.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "urbanmvs/core/timer.h"
#include "urbanmvs/mvs/patch_match.h"
#include "urbanmvs/refine/graph_refiner.h"
#include "urbanmvs/sim/synthetic_street.h"

namespace urbanmvs::refine {
namespace {

struct Score {
  double abs_rel = 0, outliers = 0, rmse = 0;
};

Score Evaluate(const std::vector<DepthNormalMaps>& maps, const sim::SyntheticStreet& street) {
  double sum = 0, sq = 0;
  size_t n = 0, out = 0, valid = 0;
  for (int f = 1; f + 1 < street.sequence.size(); ++f) {
    const ImageF& gt = street.depth[f];
    for (int y = 0; y < gt.height(); ++y) {
      for (int x = 0; x < gt.width(); ++x) {
        const float g = gt(x, y);
        if (!(g > 0)) continue;
        const float p = maps[f].depth(x, y);
        const double rel = p > 0 ? std::min(1.0, std::abs(p - g) / double(g)) : 1.0;
        sum += rel;
        out += rel > 0.1;
        ++n;
        if (p > 0) {
          sq += (p - g) * (p - g);
          ++valid;
        }
      }
    }
  }
  return {sum / n, double(out) / n, std::sqrt(sq / std::max<size_t>(valid, 1))};
}

TEST(PatchMatchRefine, RefinerRunsAtEveryLevel) {
  sim::SyntheticStreetOptions so;
  so.width = 320;
  so.height = 96;
  so.num_frames = 4;
  so.render_lidar = false;
  so.render_right = false;
  so.color = false;
  const sim::SyntheticStreet street = sim::GenerateStreet(so);
  Score score[2];
  for (int with : {0, 1}) {
    mvs::PatchMatchOptions o;
    o.min_depth = 1.0;
    o.max_depth = 80.0;
    o.random_seed = 1;
    GraphRefiner refiner{RefinerOptions()};
    Timer timer;
    mvs::PatchMatch pm(o);
    if (with) pm.SetRefiner(&refiner);
    score[with] = Evaluate(pm.Run(street.sequence), street);
    std::printf("refiner %s: abs rel %.4f, > 10 %% %.4f, rmse %.3f m; %.1f s (refine %.2f s)\n",
                with ? "on " : "off", score[with].abs_rel, score[with].outliers, score[with].rmse,
                timer.Seconds(), pm.stats().refine);
    if (with) {
      EXPECT_GT(pm.stats().refine, 0.0);  // the hook ran
    }
  }
  // Measured: abs rel 0.115 -> 0.082, rmse 7.06 -> 4.62 m, > 10 % 0.242 -> 0.186 (2026-12-13).
  EXPECT_LT(score[1].abs_rel, 0.85 * score[0].abs_rel);
  EXPECT_LT(score[1].rmse, 0.85 * score[0].rmse);
  EXPECT_LT(score[1].outliers, score[0].outliers);
}

}  // namespace
}  // namespace urbanmvs::refine
