#include <cstdio>

#include <gtest/gtest.h>

#include "urbanmvs/core/timer.h"
#include "urbanmvs/eval/depth_metrics.h"
#include "urbanmvs/mvs/patch_match.h"
#include "urbanmvs/sim/synthetic_street.h"

namespace urbanmvs {
namespace {

struct RegionError {
  double abs_rel = 0;
  double outliers = 0;  // fraction with relative error > 10 %
  int pixels = 0;
};

const ImageF* g_normal = nullptr;
RegionError Error(const ImageF& pred, const ImageF& gt, const ImageU8& labels, std::vector<sim::Label> keep) {
  RegionError e;
  double sum = 0;
  int out = 0;
  for (int y = 0; y < gt.height(); ++y) {
    for (int x = 0; x < gt.width(); ++x) {
      const float g = gt(x, y);
      if (!(g > 0)) continue;
      bool in = false;
      for (auto l : keep) in |= labels(x, y) == static_cast<uint8_t>(l);
      if (!in) continue;
      if (g_normal && keep[0] == sim::Label::kFacade && std::abs((*g_normal)(x, y, 2)) > 0.5) continue;
      const float p = pred(x, y);
      const double rel = p > 0 ? std::abs(p - g) / g : 1.0;
      sum += std::min(rel, 1.0);
      out += rel > 0.1;
      ++e.pixels;
    }
  }
  e.abs_rel = e.pixels ? sum / e.pixels : 0;
  e.outliers = e.pixels ? double(out) / e.pixels : 0;
  return e;
}

TEST(PatchMatchSynthetic, Explore) {
  sim::SyntheticStreetOptions so;
  so.width = std::getenv("W") ? std::atoi(std::getenv("W")) : 320;
  so.height = so.width * 96 / 320;
  so.num_frames = 6;
  so.render_lidar = false;
  so.render_right = false;
  so.color = false;
  const sim::SyntheticStreet street = sim::GenerateStreet(so);
  struct Config { const char* name; int scales, photo, planar, geom; bool gc; };
  for (Config c : {Config{"photo3", 1, 3, 0, 0, false}, Config{"photo8", 1, 8, 0, 0, false}, Config{"planar", 1, 3, 3, 0, false},
                   Config{"planar+geom", 1, 3, 3, 2, false}, Config{"ms", 3, 3, 3, 2, false},
                   Config{"ms+gc", 3, 3, 3, 2, true}}) {
    if (std::getenv("ONLY") && std::string(std::getenv("ONLY")) != c.name) continue;
    mvs::PatchMatchOptions o;
    o.num_scales = c.scales;
    o.num_photo_iterations = c.photo;
    o.num_planar_iterations = c.planar;
    o.num_geom_iterations = c.geom;
    o.depth_normal_consistency = c.gc;
    o.min_depth = 1.0;
    o.max_depth = 80;
    Timer t;
    mvs::PatchMatch pm(o);
    const auto maps = pm.Run(street.sequence);
    RegionError tex{}, road{}, wall{};
    for (int f = 1; f < so.num_frames - 1; ++f) {
      g_normal = &street.normal[f];
      auto a = Error(maps[f].depth, street.depth[f], street.labels[f], {sim::Label::kFacade});
      auto b = Error(maps[f].depth, street.depth[f], street.labels[f], {sim::Label::kRoadTextureless});
      auto w = Error(maps[f].depth, street.depth[f], street.labels[f], {sim::Label::kWallTextureless});
      tex.abs_rel += a.abs_rel; tex.outliers += a.outliers;
      road.abs_rel += b.abs_rel; road.outliers += b.outliers;
      wall.abs_rel += w.abs_rel; wall.outliers += w.outliers;
    }
    const int n = so.num_frames - 2;
    std::printf("%-12s textured absrel %.4f out %.3f | plain road %.4f out %.3f | white wall %.4f out %.3f  (%.1f s)\n",
                c.name, tex.abs_rel / n, tex.outliers / n, road.abs_rel / n, road.outliers / n,
                wall.abs_rel / n, wall.outliers / n, t.Seconds());
  }
}

}  // namespace
}  // namespace urbanmvs
#include "urbanmvs/eval/depth_preview.h"
#include "urbanmvs/io/image_io.h"
namespace urbanmvs {
TEST(PatchMatchSynthetic, Dump) {
  sim::SyntheticStreetOptions so;
  so.width = 320;
  so.height = 96;
  so.num_frames = 5;
  so.render_lidar = false;
  so.render_right = false;
  so.color = false;
  const sim::SyntheticStreet street = sim::GenerateStreet(so);
  mvs::PatchMatchOptions o;
  o.num_scales = 1;
  o.num_planar_iterations = 0;
  o.num_geom_iterations = 0;
  o.min_depth = 1.0;
  o.max_depth = 80;
  mvs::PatchMatch pm(o);
  const auto maps = pm.Run(street.sequence);
  eval::WriteDepthPreview("/tmp/pm_pred.png", maps[2].depth, 1, 60);
  eval::WriteDepthPreview("/tmp/pm_gt.png", street.depth[2], 1, 60);
  eval::WriteErrorPreview("/tmp/pm_err.png", maps[2].depth, street.depth[2]);
  io::WritePng("/tmp/pm_img.png", street.sequence.frames[2].image);
  ImageU8 cost(320, 96, 1);
  for (size_t i = 0; i < cost.size(); ++i) cost.data()[i] = std::min(255.f, maps[2].cost.data()[i] * 127.f);
  io::WritePng("/tmp/pm_cost.png", cost);
}
}
