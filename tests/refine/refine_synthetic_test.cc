// The refiner on the synthetic plane + box scene against its exact ground truth: accuracy against
// the input and a median filter, convergence against a 20x longer solve, sharp discontinuities,
// planar surfaces, depth/normal consistency, and the degenerate inputs (no confidence, missing
// pixels).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <thread>
#include <vector>

#include <Eigen/Dense>

#include "synthetic_scene.h"
#include "test_data.h"
#include "urbanmvs/core/error.h"
#include "urbanmvs/io/config.h"
#include "urbanmvs/refine/graph_refiner.h"

namespace urbanmvs::refine {
namespace {

using testing::AngleDeg;
using testing::LevelMapsOf;
using testing::MakeScene;
using testing::MeanRelativeError;
using testing::Median5x5;
using testing::Scene;
using testing::SceneOptions;

RefinerOptions Defaults() {
  RefinerOptions o;
  o.report_energy = true;
  return o;
}

RefineReport RefineScene(Scene& scene, const RefinerOptions& options) {
  GraphRefiner refiner(options);
  mvs::LevelMaps maps = LevelMapsOf(scene);
  return refiner.RefineWithReport(maps);
}

// Distance in pixels from (x, y) to the box outline (0 next to it), Chebyshev.
int DistanceToOutline(const Scene& s, int x, int y) {
  int best = 1 << 20;
  for (int r = 0; r < 16 && best == (1 << 20); ++r) {
    for (int dy = -r; dy <= r; ++dy) {
      for (int dx = -r; dx <= r; ++dx) {
        if (std::max(std::abs(dx), std::abs(dy)) != r || !s.on_box.InBounds(x + dx, y + dy))
          continue;
        if (s.on_box(x + dx, y + dy) != s.on_box(x, y)) best = std::min(best, r);
      }
    }
  }
  return best;
}

TEST(RefineSynthetic, MoreAccurateThanInputAndMedian) {
  Scene scene = MakeScene(SceneOptions());
  const double input_error = MeanRelativeError(scene.depth, scene.gt_depth);
  const double median_error = MeanRelativeError(Median5x5(scene.depth), scene.gt_depth);
  const RefineReport report = RefineScene(scene, Defaults());
  const double refined_error = MeanRelativeError(scene.depth, scene.gt_depth);
  std::printf(
      "abs rel: input %.4f, 5x5 median %.4f, refined %.4f; energy %.6f -> %.6f; %d nodes, %lld "
      "edges\n",
      input_error, median_error, refined_error, report.initial_energy, report.final_energy,
      report.nodes, static_cast<long long>(report.edges));
  EXPECT_GT(input_error, 0.1);  // 10 % outliers anywhere in 2-40 m
  EXPECT_LT(refined_error, 0.25 * median_error);
  EXPECT_LT(refined_error, 0.005);
  EXPECT_LT(report.final_energy, 0.2 * report.initial_energy);
  EXPECT_EQ(report.nodes, 160 * 120);
  EXPECT_GT(report.edges, 15 * 160 * 120);
}

// The final energy of `o` against a 20x longer solve, over two scenes: at most `ratio` times it.
void ExpectCloseToALongSolve(const RefinerOptions& o, double ratio) {
  RefinerOptions long_solve = o;
  long_solve.num_iterations = 20 * o.num_iterations;
  for (uint32_t seed : {1u, 2u}) {
    SceneOptions so;
    so.seed = seed;
    Scene a = MakeScene(so), b = MakeScene(so);
    const RefineReport fast = RefineScene(a, o);
    const RefineReport slow = RefineScene(b, long_solve);
    std::printf("%d neighbours, seed %u: E(input) %.6f, E(%d) %.6f, E(%d) %.6f, ratio %.4f\n",
                o.max_neighbors, seed, fast.initial_energy, fast.iterations, fast.final_energy,
                slow.iterations, slow.final_energy, fast.final_energy / slow.final_energy);
    EXPECT_LT(fast.final_energy, ratio * slow.final_energy);
    EXPECT_LE(slow.final_energy, fast.final_energy * 1.0001);
  }
}

// Measured: ratio 1.0069 on both scenes.
TEST(RefineSynthetic, EnergyWithinOnePercentOfALongSolve) {
  ExpectCloseToALongSolve(Defaults(), 1.01);
}

// The sparser graph of configs/kitti.yaml (8 neighbours, 70 iterations) converges as well: measured
// 1.0095 and 1.0089 (40 iterations 1.023, 60 iterations 1.012; other step schedules were worse).
TEST(RefineSynthetic, KittiConfigurationWithinOnePercentOfALongSolve) {
  RefinerOptions o = Defaults();
  io::Config::Load(urbanmvs::testing::SourceDir() + "/configs/kitti.yaml").Read("refine", &o);
  ASSERT_LT(o.max_neighbors, RefinerOptions().max_neighbors);
  ExpectCloseToALongSolve(o, 1.01);
}

// The box outline is both a depth step (6 m in front of 13-17 m) and an intensity edge, so the
// graph has (almost) no edges across it: the refined depth keeps the step where it is.
TEST(RefineSynthetic, DiscontinuityStaysSharp) {
  Scene scene = MakeScene(SceneOptions());
  const ImageF median = Median5x5(scene.depth);
  RefineScene(scene, Defaults());
  const int w = scene.camera.width, h = scene.camera.height;
  int adjacent = 0, adjacent_off3 = 0, adjacent_off10 = 0, farther_off3 = 0,
      median_adjacent_off10 = 0;
  int max_bleed = 0;  // the largest distance to the outline of a pixel more than 3 % off
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const int d = DistanceToOutline(scene, x, y);
      if (d > 8) continue;
      const double e = std::abs(scene.depth(x, y) - scene.gt_depth(x, y)) / scene.gt_depth(x, y);
      if (e > 0.03) max_bleed = std::max(max_bleed, d);
      if (d == 1) {
        ++adjacent;
        adjacent_off3 += e > 0.03;
        adjacent_off10 += e > 0.1;
        median_adjacent_off10 +=
            std::abs(median(x, y) - scene.gt_depth(x, y)) / scene.gt_depth(x, y) > 0.1;
      } else {
        farther_off3 += e > 0.03;
      }
    }
  }
  std::printf(
      "outline: %d adjacent pixels, %d more than 3 %% off, %d more than 10 %% off (5x5 median: "
      "%d); "
      "beyond: %d more than 3 %% off; bleeding %d px\n",
      adjacent, adjacent_off3, adjacent_off10, median_adjacent_off10, farther_off3, max_bleed);
  EXPECT_EQ(adjacent, 452);
  EXPECT_EQ(adjacent_off10, 0);             // no pixel takes the other side's depth
  EXPECT_LE(adjacent_off3, adjacent / 50);  // at most 2 % of the outline pixels are off by > 3 %
  EXPECT_EQ(farther_off3, 0);               // no bleeding beyond the pixels next to the outline
  EXPECT_LE(max_bleed, 1);
  EXPECT_GT(median_adjacent_off10,
            10 * std::max(1, adjacent_off10));  // a filter that blurs fails here
}

// Away from the outline the refined surface is the background plane: inverse depth affine in the
// pixel coordinates, normals along the plane's, 3D points on one plane.
TEST(RefineSynthetic, PlanarSurfacesStayPlanar) {
  Scene scene = MakeScene(SceneOptions());
  RefineScene(scene, Defaults());
  const int w = scene.camera.width, h = scene.camera.height;
  std::vector<Eigen::Vector3d> points;
  std::vector<double> angles;
  for (int y = 4; y < h - 4; ++y) {
    for (int x = 4; x < w - 4; ++x) {
      if (scene.on_box(x, y) || DistanceToOutline(scene, x, y) < 4) continue;
      points.push_back(scene.camera.Unproject(x, y, scene.depth(x, y)));
      angles.push_back(AngleDeg(&scene.normal(x, y, 0), &scene.gt_normal(x, y, 0)));
    }
  }
  ASSERT_GT(points.size(), 8000u);
  // Total least squares plane through the points.
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& p : points) cov += (p - mean) * (p - mean).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  const Eigen::Vector3d normal = eig.eigenvectors().col(0);
  double sq = 0, depth_sum = 0;
  for (const auto& p : points) {
    sq += std::pow(normal.dot(p - mean), 2);
    depth_sum += p.z();
  }
  const double rms = std::sqrt(sq / points.size()), mean_depth = depth_sum / points.size();
  const Eigen::Vector3d gt(scene.gt_normal(0, 0, 0), scene.gt_normal(0, 0, 1),
                           scene.gt_normal(0, 0, 2));
  const double fit_angle = std::acos(std::min(1.0, std::abs(normal.dot(gt)))) * 180.0 / M_PI;
  std::sort(angles.begin(), angles.end());
  const double median_angle = angles[angles.size() / 2],
               p99_angle = angles[angles.size() * 99 / 100];
  std::printf(
      "background: %zu points, plane residual %.4f m rms (%.5f of %.2f m), fitted normal %.3f deg "
      "from the truth; normals %.3f deg median, %.3f deg at the 99th percentile\n",
      points.size(), rms, rms / mean_depth, mean_depth, fit_angle, median_angle, p99_angle);
  EXPECT_LT(rms / mean_depth, 0.002);  // input noise: 2 % of depth
  EXPECT_LT(fit_angle, 0.5);
  EXPECT_LT(median_angle, 0.5);  // input: 4.5 degrees of noise, random on outliers
  EXPECT_LT(p99_angle, 2.0);
}

// The output normal is the normal of the output depth map: compared with the normal of the surface
// through the back-projected neighbours (central differences), away from the outline.
TEST(RefineSynthetic, DepthAndNormalsAreConsistent) {
  Scene scene = MakeScene(SceneOptions());
  RefineScene(scene, Defaults());
  const int w = scene.camera.width, h = scene.camera.height;
  std::vector<double> angles;
  for (int y = 2; y < h - 2; ++y) {
    for (int x = 2; x < w - 2; ++x) {
      if (DistanceToOutline(scene, x, y) < 3) continue;
      const auto P = [&](int u, int v) { return scene.camera.Unproject(u, v, scene.depth(u, v)); };
      Eigen::Vector3d n = (P(x + 1, y) - P(x - 1, y)).cross(P(x, y + 1) - P(x, y - 1)).normalized();
      if (n.z() > 0) n = -n;
      const float nf[3] = {static_cast<float>(n.x()), static_cast<float>(n.y()),
                           static_cast<float>(n.z())};
      angles.push_back(AngleDeg(nf, &scene.normal(x, y, 0)));
    }
  }
  std::sort(angles.begin(), angles.end());
  const double median_angle = angles[angles.size() / 2],
               p95_angle = angles[angles.size() * 95 / 100];
  std::printf(
      "normal vs normal of the depth map: %.3f deg median, %.3f deg at the 95th percentile\n",
      median_angle, p95_angle);
  EXPECT_LT(median_angle, 0.5);
  EXPECT_LT(p95_angle, 2.0);
  // And every output normal faces the camera.
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const Eigen::Vector3d ray((x - scene.camera.cx) / scene.camera.fx,
                                (y - scene.camera.cy) / scene.camera.fy, 1);
      const Eigen::Vector3d n(scene.normal(x, y, 0), scene.normal(x, y, 1), scene.normal(x, y, 2));
      ASSERT_NEAR(n.norm(), 1.0, 1e-5);
      ASSERT_LT(n.dot(ray), 0.0);
    }
  }
}

// Confidence 0 everywhere (every cost >= 1): the regulariser alone acts, from the input. Nothing
// breaks: finite depths inside the range, unit normals, and a smoother (not worse) result than the
// input.
TEST(RefineSynthetic, AllZeroConfidence) {
  Scene scene = MakeScene(SceneOptions());
  scene.cost.Fill(1.5f);
  const double input_error = MeanRelativeError(scene.depth, scene.gt_depth);
  const RefineReport report = RefineScene(scene, Defaults());
  const double refined_error = MeanRelativeError(scene.depth, scene.gt_depth);
  std::printf("zero confidence: abs rel %.4f -> %.4f, energy %.6f -> %.6f\n", input_error,
              refined_error, report.initial_energy, report.final_energy);
  for (size_t i = 0; i < scene.depth.num_pixels(); ++i) {
    ASSERT_TRUE(std::isfinite(scene.depth.data()[i]));
    ASSERT_GE(scene.depth.data()[i], 1.f * 0.9999f);
    ASSERT_LE(scene.depth.data()[i], 80.f * 1.0001f);
    const float* n = scene.normal.data() + 3 * i;
    ASSERT_NEAR(std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]), 1.0, 1e-5);
  }
  EXPECT_TRUE(std::isfinite(report.final_energy));
  EXPECT_LT(report.final_energy, report.initial_energy);
  EXPECT_LT(refined_error, input_error);
}

// Pixels without an estimate (depth 0: masked; NaN: rejected) are not part of the graph: they come
// back untouched, and their neighbours are refined as well as elsewhere.
TEST(RefineSynthetic, MissingPixelsAreKept) {
  Scene scene = MakeScene(SceneOptions());
  const Scene input = scene;
  const int w = scene.camera.width;
  for (int y = 10; y < 30; ++y) {
    for (int x = 10; x < 40; ++x) scene.depth(x, y) = 0.f;  // a masked block on the background
  }
  for (int k = 0; k < 50; ++k) scene.depth((37 * k) % w, (11 * k) % scene.camera.height) = NAN;
  const ImageF depth_in = scene.depth, normal_in = scene.normal;
  const RefineReport report = RefineScene(scene, Defaults());
  int missing = 0;
  double error_near = 0;
  int near = 0;
  for (int y = 0; y < scene.camera.height; ++y) {
    for (int x = 0; x < w; ++x) {
      const float d = depth_in(x, y);
      if (!(d > 0.f)) {
        ++missing;
        if (d == 0.f) {
          ASSERT_EQ(scene.depth(x, y), 0.f);
        } else {
          ASSERT_TRUE(std::isnan(scene.depth(x, y)));
        }
        for (int c = 0; c < 3; ++c) ASSERT_EQ(scene.normal(x, y, c), normal_in(x, y, c));
      } else if (y >= 8 && y < 32 && x >= 8 && x < 42) {  // the ring around the masked block
        error_near += std::abs(scene.depth(x, y) - scene.gt_depth(x, y)) / scene.gt_depth(x, y);
        ++near;
      }
    }
  }
  EXPECT_EQ(report.nodes, 160 * 120 - missing);
  EXPECT_GE(missing, 600);
  std::printf("missing pixels: %d kept, abs rel around the masked block %.5f\n", missing,
              error_near / near);
  EXPECT_LT(error_near / near, 0.005);
  (void)input;
}

// Same input, same output: on any number of threads, and from several threads sharing one refiner.
TEST(RefineSynthetic, DeterministicAndThreadSafe) {
  RefinerOptions one = Defaults();
  one.num_threads = 1;
  RefinerOptions two = Defaults();
  two.num_threads = 2;
  Scene a = MakeScene(SceneOptions()), b = a;
  RefineScene(a, one);
  RefineScene(b, two);
  EXPECT_EQ(a.depth.vector(), b.depth.vector());
  EXPECT_EQ(a.normal.vector(), b.normal.vector());

  GraphRefiner shared(two);
  std::vector<Scene> scenes(3, MakeScene(SceneOptions()));
  std::vector<std::thread> threads;
  for (Scene& s : scenes) {
    threads.emplace_back([&shared, &s] {
      mvs::LevelMaps maps = LevelMapsOf(s);
      shared.Refine(maps);
    });
  }
  for (auto& t : threads) t.join();
  for (const Scene& s : scenes) EXPECT_EQ(s.depth.vector(), a.depth.vector());
}

// Degenerate sizes and inputs: a single pixel, a strip narrower than the window, no estimate at
// all.
TEST(RefineSynthetic, TinyAndEmptyInputs) {
  GraphRefiner refiner(Defaults());
  for (const auto& size : {std::pair<int, int>{1, 1}, {3, 2}, {2, 40}}) {
    Scene s;
    const int w = size.first, h = size.second;
    s.camera.width = w;
    s.camera.height = h;
    s.camera.fx = s.camera.fy = 100.0;
    s.camera.cx = 0.5 * (w - 1);
    s.camera.cy = 0.5 * (h - 1);
    s.image = ImageU8(w, h, 1, 128);
    s.depth = ImageF(w, h);
    for (int i = 0; i < w * h; ++i) s.depth.data()[i] = 10.f + 0.1f * static_cast<float>(i % 3);
    s.normal = ImageF(w, h, 3);
    for (int i = 0; i < w * h; ++i) s.normal.data()[3 * i + 2] = -1.f;
    s.cost = ImageF(w, h, 1, 0.3f);
    mvs::LevelMaps maps = LevelMapsOf(s);
    const RefineReport r = refiner.RefineWithReport(maps);
    EXPECT_EQ(r.nodes, w * h);
    for (size_t i = 0; i < s.depth.num_pixels(); ++i) {
      EXPECT_TRUE(s.depth.data()[i] >= 10.f && s.depth.data()[i] <= 10.2f) << s.depth.data()[i];
    }
  }
  Scene s = MakeScene(SceneOptions());
  s.depth.Fill(0.f);
  const ImageF normal_in = s.normal;
  mvs::LevelMaps maps = LevelMapsOf(s);
  const RefineReport r = refiner.RefineWithReport(maps);
  EXPECT_EQ(r.nodes, 0);
  EXPECT_EQ(r.edges, 0);
  EXPECT_EQ(r.final_energy, 0.0);
  for (size_t i = 0; i < s.depth.num_pixels(); ++i) ASSERT_EQ(s.depth.data()[i], 0.f);
  EXPECT_EQ(s.normal.vector(), normal_in.vector());
}

TEST(RefineSynthetic, BadInputNamesTheProblem) {
  Scene scene = MakeScene(SceneOptions());
  GraphRefiner refiner(Defaults());
  mvs::LevelMaps maps = LevelMapsOf(scene);
  maps.frame = 7;
  maps.level = 2;
  maps.min_depth = 0.f;
  try {
    refiner.Refine(maps);
    FAIL() << "a depth range starting at 0 was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("frame 7, level 2"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("depth range"), std::string::npos) << e.what();
  }
  maps = LevelMapsOf(scene);
  ImageF small(10, 10);
  maps.cost = &small;
  EXPECT_THROW(refiner.Refine(maps), InputError);
  maps = LevelMapsOf(scene);
  maps.normal = nullptr;
  EXPECT_THROW(refiner.Refine(maps), InputError);
  // The CPU backend has no device path: the hook's caller falls back to Refine().
  mvs::DeviceLevelMaps device;
  EXPECT_FALSE(refiner.RefineOnDevice(device));
}

}  // namespace
}  // namespace urbanmvs::refine
