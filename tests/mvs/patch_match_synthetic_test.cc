// PatchMatch on the synthetic street against exact ground truth, stage by stage
// (../shared/reference/ALGORITHM.md's schedule): photometric only, + planar priors, + geometric
// consistency, + multi-scale, + depth-normal consistency, + the ground hypothesis. Every number is
// the mean over three streets (street seed and PatchMatch seed both varied), evaluated on the inner
// frames (the first and last frames see the road only in one direction).
#include <cmath>
#include <cstdio>
#include <map>
#include <string>

#include <gtest/gtest.h>

#include "relative_error.h"
#include "urbanmvs/core/timer.h"
#include "urbanmvs/mvs/patch_match.h"
#include "urbanmvs/sim/synthetic_street.h"

namespace urbanmvs {
namespace {

using sim::Label;

struct RegionError {
  double abs_rel = 0;   // mean relative error, capped at 1 (a missing depth counts 1)
  double outliers = 0;  // fraction with relative error > 10%
};

// Local texture of the reference image: standard deviation of the 7x7 window, grey levels.
ImageF LocalStd(const ImageU8& grey) {
  ImageF out(grey.width(), grey.height(), 1, 0.f);
  for (int y = 3; y < grey.height() - 3; ++y) {
    for (int x = 3; x < grey.width() - 3; ++x) {
      double s = 0, s2 = 0;
      for (int dy = -3; dy <= 3; ++dy) {
        for (int dx = -3; dx <= 3; ++dx) {
          const double v = grey(x + dx, y + dy);
          s += v;
          s2 += v * v;
        }
      }
      const double m = s / 49;
      out(x, y) = static_cast<float>(std::sqrt(std::max(0.0, s2 / 49 - m * m)));
    }
  }
  return out;
}

// kAll: every pixel with ground truth. kParallax: the surfaces a multi-view method can resolve from
// this motion: nearer than kParallaxDepth (the far end of the street sits at the focus of
// expansion) and not the plain white wall. kTexturedFacade: street-side facades of kParallax with
// texture under the window.
enum class Region { kAll, kParallax, kTexturedFacade, kPlainRoad };
constexpr float kParallaxDepth = 30.f;

bool InRegion(Region region, const sim::SyntheticStreet& street, const ImageF& texture, int f,
              int x, int y) {
  const auto label = static_cast<Label>(street.labels[f](x, y));
  const bool parallax = street.depth[f](x, y) < kParallaxDepth && label != Label::kWallTextureless;
  switch (region) {
    case Region::kAll:
      return true;
    case Region::kParallax:
      return parallax;
    case Region::kPlainRoad:
      return label == Label::kRoadTextureless;
    case Region::kTexturedFacade:
      return parallax && label == Label::kFacade && std::abs(street.normal[f](x, y, 2)) < 0.5f &&
             texture(x, y) > 8.f;
  }
  return false;
}

RegionError Evaluate(const std::vector<DepthNormalMaps>& maps, const sim::SyntheticStreet& street,
                     Region region) {
  double sum = 0;
  size_t n = 0, out = 0;
  for (int f = 1; f + 1 < street.sequence.size(); ++f) {
    const ImageF texture = LocalStd(ToGrey(street.sequence.frames[f].image));
    const ImageF& gt = street.depth[f];
    for (int y = 0; y < gt.height(); ++y) {
      for (int x = 0; x < gt.width(); ++x) {
        const float g = gt(x, y);
        if (!(g > 0) || !InRegion(region, street, texture, f, x, y)) continue;
        const float p = maps[f].depth(x, y);
        const double rel = testing::CappedRelativeError(p, g);
        sum += rel;
        out += rel > 0.1;
        ++n;
      }
    }
  }
  return {n ? sum / n : 0.0, n ? double(out) / n : 0.0};
}

struct Stage {
  const char* name;
  int scales, planar, geom;
  bool consistency;
  bool ground = false;  // the ground hypothesis and floor at the street's camera height
};

const Stage kStages[] = {{"photometric", 1, 0, 0, false}, {"+planar", 1, 3, 0, false},
                         {"+geometric", 1, 3, 2, false},  {"+multi-scale", 3, 3, 2, false},
                         {"+consistency", 3, 3, 2, true}, {"+ground", 3, 3, 2, true, true}};

// Mean errors per stage and region over three streets (computed once, shared by the tests below).
const std::map<std::string, std::map<Region, RegionError>>& StageErrors() {
  static const auto* result = [] {
    auto* errors = new std::map<std::string, std::map<Region, RegionError>>();
    const int kStreets = 3;
    for (int seed = 1; seed <= kStreets; ++seed) {
      sim::SyntheticStreetOptions so;
      so.width = 320;
      so.height = 96;
      so.num_frames = 4;
      so.seed = seed;
      so.render_lidar = false;
      so.render_right = false;
      so.color = false;
      const sim::SyntheticStreet street = sim::GenerateStreet(so);
      for (const Stage& stage : kStages) {
        mvs::PatchMatchOptions o;
        o.min_depth = 1.0;
        o.max_depth = 80.0;
        o.random_seed = static_cast<uint64_t>(seed);
        o.num_scales = stage.scales;
        o.num_planar_iterations = stage.planar;
        o.num_geom_iterations = stage.geom;
        o.depth_normal_consistency = stage.consistency;
        if (stage.ground) {
          o.ground_height = so.camera_height;
          o.ground_floor_tolerance = 0.5;
        }
        Timer timer;
        mvs::PatchMatch pm(o);
        const auto maps = pm.Run(street.sequence);
        for (Region r :
             {Region::kAll, Region::kParallax, Region::kTexturedFacade, Region::kPlainRoad}) {
          const RegionError e = Evaluate(maps, street, r);
          (*errors)[stage.name][r].abs_rel += e.abs_rel / kStreets;
          (*errors)[stage.name][r].outliers += e.outliers / kStreets;
        }
        std::printf("street %d %-14s %.1f s\n", seed, stage.name, timer.Seconds());
      }
    }
    std::printf("AbsRel / fraction > 10%%\n%-14s %18s %18s %18s %18s\n", "stage", "all", "parallax",
                "textured facades", "plain road");
    for (const Stage& stage : kStages) {
      std::printf("%-14s", stage.name);
      for (Region r :
           {Region::kAll, Region::kParallax, Region::kTexturedFacade, Region::kPlainRoad}) {
        const RegionError& e = (*errors)[stage.name][r];
        std::printf("   %7.4f / %6.3f", e.abs_rel, e.outliers);
      }
      std::printf("\n");
    }
    return errors;
  }();
  return *result;
}

TEST(PatchMatchSynthetic, PhotometricOnlyIsAccurateOnTexturedFacades) {
  EXPECT_LT(StageErrors().at("photometric").at(Region::kTexturedFacade).abs_rel, 0.05);
}

TEST(PatchMatchSynthetic, PlanarPriorsCutTheErrorOnThePlainRoad) {
  const auto& e = StageErrors();
  EXPECT_LT(e.at("+planar").at(Region::kPlainRoad).abs_rel,
            0.7 * e.at("photometric").at(Region::kPlainRoad).abs_rel);
}

// Multi-scale estimation and geometric consistency (ACMM) exist for the weakly textured surfaces:
// there they must cut the outliers by 30%; on all surfaces with parallax they must still reduce
// them.
TEST(PatchMatchSynthetic, MultiScaleAndGeometricConsistencyCutOutliers) {
  const auto& e = StageErrors();
  EXPECT_LT(e.at("+multi-scale").at(Region::kPlainRoad).outliers,
            0.7 * e.at("+planar").at(Region::kPlainRoad).outliers);
  EXPECT_LT(e.at("+multi-scale").at(Region::kParallax).outliers,
            0.9 * e.at("+planar").at(Region::kParallax).outliers);
}

// The road plane from the rig fixes the plain road, where no match and no triangulated prior can.
TEST(PatchMatchSynthetic, GroundHypothesisCutsTheErrorOnThePlainRoad) {
  const auto& e = StageErrors();
  EXPECT_LT(e.at("+ground").at(Region::kPlainRoad).abs_rel,
            0.9 * e.at("+consistency").at(Region::kPlainRoad).abs_rel);
}

TEST(PatchMatchSynthetic, EveryStageImprovesOrHolds) {
  const auto& e = StageErrors();
  for (size_t i = 1; i < std::size(kStages); ++i) {
    const RegionError before = e.at(kStages[i - 1].name).at(Region::kParallax);
    const RegionError after = e.at(kStages[i].name).at(Region::kParallax);
    // "Holds": within 2% of the previous stage's error (the spread between random seeds).
    EXPECT_LE(after.abs_rel, 1.02 * before.abs_rel) << kStages[i].name;
    EXPECT_LE(after.outliers, 1.02 * before.outliers) << kStages[i].name;
  }
}

}  // namespace
}  // namespace urbanmvs
