// Delaunay planes: exact on a plane, no triangles across gaps or depth jumps.
#include <cmath>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>

#include "urbanmvs/sensors/triangle_planes.h"

namespace urbanmvs::sensors {
namespace {

PinholeCamera Camera() {
  PinholeCamera c;
  c.width = 640;
  c.height = 200;
  c.fx = c.fy = 300;
  c.cx = 319.5;
  c.cy = 60.5;
  return c;
}

constexpr double kHeight = 1.65;  // the road plane y = 1.65 m in the camera frame (y down)

double RoadDepth(const PinholeCamera& c, double v) { return kHeight * c.fy / (v - c.cy); }

// Samples on the road at jittered sub-pixel positions, like LiDAR rows.
SparseDepth RoadSamples(const PinholeCamera& c) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> jitter(-0.45f, 0.45f);
  SparseDepth samples;
  for (int v = 66; v < 200; v += 4) {
    for (int u = 0; u < 640; u += 3) {
      DepthSample s;
      s.u = std::clamp(u + jitter(rng), 0.f, 639.f);
      s.v = std::clamp(v + jitter(rng), 0.f, 199.f);
      s.depth = static_cast<float>(RoadDepth(c, s.v));
      samples.push_back(s);
    }
  }
  return samples;
}

TEST(TrianglePlanes, ReproduceAPlanarRoadExactly) {
  const PinholeCamera camera = Camera();
  TrianglePlaneStats stats;
  const SeedMap map = TriangulateSamples(RoadSamples(camera), camera, {}, &stats);
  EXPECT_GT(stats.num_kept, 0.95 * stats.num_triangles);
  // The hull of the samples spans rows ~66..199: almost all of them are seeded.
  EXPECT_GT(map.NumSeeded(), 0.95 * 640 * (199 - 67));
  EXPECT_EQ(map.NumSeeded(), stats.num_seeded_pixels);
  double worst_depth = 0, worst_normal = 0, sum_normal = 0;
  for (int y = 0; y < 200; ++y) {
    for (int x = 0; x < 640; ++x) {
      if (!map.valid(x, y)) continue;
      const double expected = RoadDepth(camera, y);
      worst_depth = std::max(worst_depth, std::abs(map.depth(x, y) - expected) / expected);
      const Eigen::Vector3d n(map.normal(x, y, 0), map.normal(x, y, 1), map.normal(x, y, 2));
      const double angle = std::acos(std::min(1.0, n.dot(Eigen::Vector3d(0, -1, 0))));
      worst_normal = std::max(worst_normal, angle);
      sum_normal += angle;
    }
  }
  // Exact up to the float rounding of the samples (u, v and depth are floats): a few 1e-7 in depth;
  // the normal of a triangle a few pixels wide at 20 m turns by hundredths of a degree under such
  // rounding.
  EXPECT_LT(worst_depth, 2e-6);
  EXPECT_LT(worst_normal * 180 / 3.14159265, 0.1);
  EXPECT_LT(sum_normal / map.NumSeeded() * 180 / 3.14159265, 0.01);
}

TEST(TrianglePlanes, DropTrianglesAcrossADepthJump) {
  const PinholeCamera camera = Camera();
  // A fronto-parallel wall at 10 m on the left half, one at 30 m on the right, samples every 4 px.
  SparseDepth samples;
  for (int v = 0; v < 200; v += 4) {
    for (int u = 0; u < 640; u += 4) {
      DepthSample s;
      s.u = static_cast<float>(u);
      s.v = static_cast<float>(v);
      s.depth = u < 320 ? 10.f : 30.f;
      samples.push_back(s);
    }
  }
  TrianglePlaneStats stats;
  const SeedMap map = TriangulateSamples(samples, camera, {}, &stats);
  EXPECT_GT(stats.num_depth_jump, 0u);
  int left = 0, right = 0;
  for (int y = 0; y < 200; ++y) {
    for (int x = 0; x < 640; ++x) {
      if (!map.valid(x, y)) continue;
      const float d = map.depth(x, y);
      ASSERT_TRUE(std::abs(d - 10.f) < 1e-4f || std::abs(d - 30.f) < 1e-3f)
          << x << "," << y << ": " << d;
      left += x < 318;
      right += x > 320;
    }
  }
  EXPECT_EQ(left,
            317 * 197);  // columns 0..316 of rows 0..196 (the last sample row and column: 196, 316)
  EXPECT_GT(right, 300 * 190);
  // Between the columns 316 and 320 nothing is seeded.
  for (int y = 0; y < 197; ++y) {
    for (int x = 317; x < 320; ++x) EXPECT_FALSE(map.valid(x, y)) << x << "," << y;
  }
}

TEST(TrianglePlanes, DropTrianglesWithLongEdges) {
  const PinholeCamera camera = Camera();
  // Three points 40 degrees apart: one huge triangle.
  SparseDepth samples(3);
  samples[0].u = 50;
  samples[0].v = 20;
  samples[1].u = 600;
  samples[1].v = 30;
  samples[2].u = 300;
  samples[2].v = 190;
  for (DepthSample& s : samples) s.depth = 10;
  TrianglePlaneStats stats;
  EXPECT_EQ(TriangulateSamples(samples, camera, {}, &stats).NumSeeded(), 0u);
  EXPECT_EQ(stats.num_triangles, 1u);
  EXPECT_EQ(stats.num_long_edge, 1u);
  TrianglePlaneOptions wide;
  wide.max_edge_angle_deg = 90;
  EXPECT_GT(TriangulateSamples(samples, camera, wide).NumSeeded(), 40000u);
}

TEST(TrianglePlanes, DropGrazingTriangles) {
  const PinholeCamera camera = Camera();
  // A plane seen almost edge-on: a wall along the optical axis, depth 5 m .. 7 m over 3 columns.
  SparseDepth samples;
  for (int v = 0; v < 200; v += 4) {
    for (int k = 0; k < 3; ++k) {
      DepthSample s;
      s.u = 400.f + 2 * k;
      s.v = static_cast<float>(v);
      s.depth = 5.f + k;
      samples.push_back(s);
    }
  }
  TrianglePlaneOptions o;
  o.max_depth_ratio = 2.0;
  o.min_incidence_deg = 5;
  TrianglePlaneStats stats;
  EXPECT_EQ(TriangulateSamples(samples, camera, o, &stats).NumSeeded(), 0u);
  EXPECT_EQ(stats.num_grazing, stats.num_triangles);
}

TEST(TrianglePlanes, CheckNamesTheField) {
  TrianglePlaneOptions o;
  std::string error;
  EXPECT_TRUE(o.Check(&error));
  o.max_depth_ratio = 1.0;
  EXPECT_FALSE(o.Check(&error));
  EXPECT_NE(error.find("max_depth_ratio"), std::string::npos);
  EXPECT_THROW(TriangulateSamples({}, Camera(), o), std::invalid_argument);
  o = TrianglePlaneOptions();
  o.min_incidence_deg = 90;
  EXPECT_FALSE(o.Check(&error));
  EXPECT_NE(error.find("min_incidence_deg"), std::string::npos);
}

}  // namespace
}  // namespace urbanmvs::sensors
