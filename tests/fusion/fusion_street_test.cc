// Fusion on the synthetic street: the exact rendered depth and normals with noise (and outliers),
// and a CPU PatchMatch run, scored against the analytic scene: the share of fused points within
// max(5 cm, 1 % of depth) of the true surface, and completeness.
#include <cmath>
#include <cstdio>
#include <random>
#include <unordered_map>
#include <vector>

#include <gtest/gtest.h>

#include "urbanmvs/fusion/streaming_fusion.h"
#include "urbanmvs/mvs/patch_match.h"
#include "urbanmvs/sim/synthetic_street.h"

namespace urbanmvs::fusion {
namespace {

sim::SyntheticStreetOptions StreetOptions(int width, int height, int frames) {
  sim::SyntheticStreetOptions o;
  o.width = width;
  o.height = height;
  o.num_frames = frames;
  o.render_lidar = false;
  o.render_right = false;
  o.keypoints_per_frame = 0;
  return o;
}

const sim::SyntheticStreet& Street() {
  static const sim::SyntheticStreet street = sim::GenerateStreet(StreetOptions(320, 96, 12));
  return street;
}

// Ground truth with relative Gaussian depth noise, normal noise, and a fraction of gross outliers
// (depth scaled by a factor in [1.15, 1.5] or its inverse).
DepthNormalMaps NoisyMaps(const sim::SyntheticStreet& street, int k, double depth_sigma,
                          double normal_sigma, double outliers, uint32_t seed) {
  std::mt19937 rng(seed * 7919u + static_cast<uint32_t>(k));
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  const ImageF& depth = street.depth[k];
  const ImageF& normal = street.normal[k];
  DepthNormalMaps m = DepthNormalMaps::Allocate(depth.width(), depth.height());
  for (int y = 0; y < depth.height(); ++y) {
    for (int x = 0; x < depth.width(); ++x) {
      const float d = depth(x, y);
      if (!(d > 0.f)) continue;
      double scale = 1.0 + depth_sigma * gauss(rng);
      if (uniform(rng) < outliers) {
        const double f = 1.15 + 0.35 * uniform(rng);
        scale = uniform(rng) < 0.5 ? f : 1.0 / f;
      }
      m.depth(x, y) = static_cast<float>(d * scale);
      Eigen::Vector3d n(normal(x, y, 0), normal(x, y, 1), normal(x, y, 2));
      n += normal_sigma * Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng));
      n.normalize();
      for (int c = 0; c < 3; ++c) m.normal(x, y, c) = static_cast<float>(n[c]);
      m.cost(x, y) = 0.1f;
    }
  }
  return m;
}

struct Score {
  int64_t points = 0;
  double accurate = 0;              // share within max(5 cm, 1 % of depth) of the true surface
  double median_error_m = 0;        // point-to-surface distance
  double surface_completeness = 0;  // share of true surface samples with a fused point that close
  double pixel_completeness = 0;    // FusionStats::Completeness()
};

// Distance of a fused point of reference `frame` to the true surface: the plane of the surface hit
// by the reference camera's ray through the point.
double SurfaceDistance(const sim::SyntheticStreet& street, int frame, const Eigen::Vector3f& p) {
  const Eigen::Vector3d c = street.sequence.frames[frame].T_world_camera.translation();
  const Eigen::Vector3d dir = (p.cast<double>() - c).normalized();
  sim::SurfaceHit hit;
  if (!street.scene.Intersect(c, dir, 1e4, &hit)) return INFINITY;
  return std::abs((p.cast<double>() - hit.point).dot(hit.normal));
}

// Points hashed on a grid, to find the nearest within a radius.
class PointGrid {
 public:
  explicit PointGrid(double cell) : cell_(cell) {}
  void Add(const Eigen::Vector3f& p) { cells_[Key(Cell(p.cast<double>()))].push_back(p); }
  bool AnyWithin(const Eigen::Vector3d& q, double radius) const {
    const Eigen::Vector3i c = Cell(q);
    const int r = static_cast<int>(std::ceil(radius / cell_));
    for (int dz = -r; dz <= r; ++dz) {
      for (int dy = -r; dy <= r; ++dy) {
        for (int dx = -r; dx <= r; ++dx) {
          const auto it = cells_.find(Key(c + Eigen::Vector3i(dx, dy, dz)));
          if (it == cells_.end()) continue;
          for (const Eigen::Vector3f& p : it->second) {
            if ((p.cast<double>() - q).norm() <= radius) return true;
          }
        }
      }
    }
    return false;
  }

 private:
  Eigen::Vector3i Cell(const Eigen::Vector3d& p) const {
    return (p / cell_).array().floor().cast<int>();
  }
  static int64_t Key(const Eigen::Vector3i& c) {
    return (static_cast<int64_t>(c.x() + (1 << 20)) << 42) |
           (static_cast<int64_t>(c.y() + (1 << 20)) << 21) |
           static_cast<int64_t>(c.z() + (1 << 20));
  }
  double cell_;
  std::unordered_map<int64_t, std::vector<Eigen::Vector3f>> cells_;
};

double Tolerance(double depth) { return std::max(0.05, 0.01 * depth); }

Score Evaluate(const sim::SyntheticStreet& street, const std::vector<FusedBatch>& batches,
               const FusionStats& stats, int first_gt_frame, int last_gt_frame) {
  Score s;
  std::vector<double> errors;
  PointGrid grid(0.25);
  int64_t good = 0;
  for (const FusedBatch& b : batches) {
    const Pose T_cam_world = street.sequence.frames[b.frame].T_world_camera.inverse();
    for (const Eigen::Vector3f& p : b.cloud.points) {
      const double e = SurfaceDistance(street, b.frame, p);
      const double z = (T_cam_world * p.cast<double>()).z();
      good += e <= Tolerance(z);
      errors.push_back(e);
      grid.Add(p);
    }
  }
  s.points = static_cast<int64_t>(errors.size());
  s.accurate = s.points ? static_cast<double>(good) / s.points : 0;
  if (!errors.empty()) {
    std::nth_element(errors.begin(), errors.begin() + errors.size() / 2, errors.end());
    s.median_error_m = errors[errors.size() / 2];
  }
  // Surface completeness over the true surface samples of the middle frames (every 2nd pixel).
  int64_t samples = 0, covered = 0;
  for (int k = first_gt_frame; k <= last_gt_frame; ++k) {
    const Frame& f = street.sequence.frames[k];
    const ImageF& depth = street.depth[k];
    for (int y = 0; y < depth.height(); y += 2) {
      for (int x = 0; x < depth.width(); x += 2) {
        const float d = depth(x, y);
        if (!(d > 0.f) || d > 60.f) continue;
        const Eigen::Vector3d X = f.T_world_camera * f.camera.Unproject(x, y, d);
        ++samples;
        covered += grid.AnyWithin(X, Tolerance(d));
      }
    }
  }
  s.surface_completeness = samples ? static_cast<double>(covered) / samples : 0;
  s.pixel_completeness = stats.Completeness();
  return s;
}

Score FuseStreet(const sim::SyntheticStreet& street, const FusionOptions& options,
                 const std::function<DepthNormalMaps(int)>& maps_of,
                 FusionStats* stats_out = nullptr) {
  StreamingFusion fusion(options);
  std::vector<FusedBatch> batches;
  const int n = street.sequence.size();
  for (int k = 0; k < n; ++k) {
    for (FusedBatch& b : fusion.Push(k, street.sequence.frames[k], maps_of(k))) {
      batches.push_back(std::move(b));
    }
  }
  for (FusedBatch& b : fusion.Finish()) batches.push_back(std::move(b));
  if (stats_out != nullptr) *stats_out = fusion.stats();
  return Evaluate(street, batches, fusion.stats(), 2, n - 3);
}

void Print(const char* name, const Score& s) {
  std::printf(
      "%-28s points %7lld  within max(5cm,1%%) %.4f  median %.4f m  surface completeness "
      "%.3f  pixel completeness %.3f\n",
      name, static_cast<long long>(s.points), s.accurate, s.median_error_m, s.surface_completeness,
      s.pixel_completeness);
}

TEST(FusionStreet, ExactDepthWithNoise) {
  const sim::SyntheticStreet& street = Street();
  const Score s = FuseStreet(street, FusionOptions(),
                             [&](int k) { return NoisyMaps(street, k, 0.002, 0.01, 0.0, 1); });
  Print("gt + 0.2% noise", s);
  ::testing::Test::RecordProperty("accurate", std::to_string(s.accurate));
  ::testing::Test::RecordProperty("surface_completeness", std::to_string(s.surface_completeness));
  EXPECT_GT(s.points, 50000);
  EXPECT_GE(s.accurate, 0.95);
  EXPECT_LT(s.median_error_m, 0.02);
  EXPECT_GT(s.surface_completeness, 0.8);
  EXPECT_GT(s.pixel_completeness, 0.7);
}

TEST(FusionStreet, OutliersAreRejected) {
  const sim::SyntheticStreet& street = Street();
  const Score s = FuseStreet(street, FusionOptions(),
                             [&](int k) { return NoisyMaps(street, k, 0.002, 0.01, 0.1, 2); });
  Print("gt + noise + 10% outliers", s);
  EXPECT_GE(s.accurate, 0.95);
  EXPECT_GT(s.surface_completeness, 0.75);
}

TEST(FusionStreet, NoiseIsAveragedDown) {
  // 1 % depth noise in, fused points much closer than that: the n + 1 average (and epsilon = 1 %
  // cutting the tails).
  const sim::SyntheticStreet& street = Street();
  FusionOptions o;
  o.max_relative_depth = 0.03f;
  const Score s =
      FuseStreet(street, o, [&](int k) { return NoisyMaps(street, k, 0.01, 0.01, 0.0, 3); });
  Print("gt + 1% noise", s);
  EXPECT_GE(s.accurate, 0.95);
  EXPECT_LT(s.median_error_m, 0.03);  // 1 % of the street's 5-60 m depths is 5-60 cm
}

TEST(FusionStreet, PatchMatchOnTheCpu) {
  static const sim::SyntheticStreet street = sim::GenerateStreet(StreetOptions(320, 96, 6));
  mvs::PatchMatchOptions pm;
  pm.num_scales = 1;
  pm.num_planar_iterations = 0;
  pm.num_geom_iterations = 1;
  pm.min_depth = 1.0;
  pm.max_depth = 80.0;
  pm.refine = false;
  mvs::PatchMatch patch_match(pm);
  const std::vector<DepthNormalMaps> maps = patch_match.Run(street.sequence);
  ASSERT_EQ(maps.size(), 6u);
  FusionOptions o;
  o.window_radius = 2;
  const Score s = FuseStreet(street, o, [&](int k) { return DepthNormalMaps(maps[k]); });
  Print("PatchMatch (CPU)", s);
  ::testing::Test::RecordProperty("patch_match_accurate", std::to_string(s.accurate));
  // A short single-scale CPU run (3 photometric iterations, 1 geometric pass): noisy normals, so
  // the paper's theta = 10 deg and epsilon = 1 % keep few pixels (measured: 5116 points, 97.1 %
  // within the tolerance, pixel completeness 0.07; theta = 30 deg gives 13k points at 92.8 %).
  EXPECT_GT(s.points, 4000);
  EXPECT_GE(s.accurate, 0.95);
  EXPECT_GT(s.surface_completeness, 0.15);
}

}  // namespace
}  // namespace urbanmvs::fusion
