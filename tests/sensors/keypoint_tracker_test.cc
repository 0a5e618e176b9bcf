// The built-in SLAM stand-in: triangulation, and KLT tracks on the synthetic street against the
// exact depth.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "sensor_street.h"
#include "urbanmvs/core/error.h"
#include "urbanmvs/sensors/keypoint_tracker.h"
#include "urbanmvs/sensors/tracked_keypoint_provider.h"

namespace urbanmvs::sensors {
namespace {

using testing::SensorStreet;

PinholeCamera Camera() {
  PinholeCamera c;
  c.width = 640;
  c.height = 480;
  c.fx = c.fy = 500;
  c.cx = 319.5;
  c.cy = 239.5;
  return c;
}

std::vector<PointObservation> Observe(const Eigen::Vector3d& X, const std::vector<Pose>& poses) {
  std::vector<PointObservation> obs;
  for (const Pose& T : poses) obs.push_back({Camera().Project(T.inverse() * X), Camera(), T});
  return obs;
}

std::vector<Pose> DrivingPoses(int n, double step) {
  std::vector<Pose> poses;
  for (int i = 0; i < n; ++i) {
    Pose T = Pose::Identity();
    T.linear() = Eigen::AngleAxisd(0.02 * i, Eigen::Vector3d::UnitY()).toRotationMatrix();
    T.translation() = Eigen::Vector3d(0.1 * i, 0, step * i);
    poses.push_back(T);
  }
  return poses;
}

TEST(Triangulation, ExactObservationsGiveThePoint) {
  const Eigen::Vector3d X(2.5, -1.0, 18.0);
  const auto obs = Observe(X, DrivingPoses(4, 1.4));
  for (TriangulationMethod m : {TriangulationMethod::kDlt, TriangulationMethod::kMidpoint}) {
    Eigen::Vector3d Y;
    ASSERT_TRUE(TriangulatePoint(obs, m, &Y)) << ToString(m);
    EXPECT_LT((Y - X).norm(), 1e-8) << ToString(m);
  }
  // 4.2 m of baseline at ~18 m: the largest ray angle is the first-to-last one.
  const double angle = TriangulationAngleDeg(obs, X);
  const Eigen::Vector3d a = (X - obs[0].T_world_camera.translation()).normalized();
  const Eigen::Vector3d b = (X - obs[3].T_world_camera.translation()).normalized();
  EXPECT_NEAR(angle, std::acos(a.dot(b)) * 180 / 3.14159265358979, 1e-9);
  EXPECT_GT(angle, 1);
}

TEST(Triangulation, NoisyObservationsStayCloseAndParallelRaysFail) {
  const Eigen::Vector3d X(-3.0, 0.5, 25.0);
  auto obs = Observe(X, DrivingPoses(5, 1.4));
  const double noise[] = {0.3, -0.2, 0.25, -0.3, 0.1};
  for (size_t i = 0; i < obs.size(); ++i) obs[i].pixel += Eigen::Vector2d(noise[i], -noise[i]);
  for (TriangulationMethod m : {TriangulationMethod::kDlt, TriangulationMethod::kMidpoint}) {
    Eigen::Vector3d Y;
    ASSERT_TRUE(TriangulatePoint(obs, m, &Y));
    EXPECT_LT(std::abs(Y.z() - X.z()) / X.z(), 0.05) << ToString(m);
  }
  // Two cameras at the same centre: no triangulation.
  const std::vector<Pose> same(2, Pose::Identity());
  Eigen::Vector3d Y;
  EXPECT_FALSE(TriangulatePoint(Observe(X, same), TriangulationMethod::kMidpoint, &Y));
  EXPECT_FALSE(TriangulatePoint(Observe(X, {Pose::Identity()}), TriangulationMethod::kDlt, &Y));
}

// The tracker needs more pixels than the shared 320 x 96 street has: 640 x 192, 6 frames, cameras
// only.
const sim::SyntheticStreet& TrackerStreet() {
  static const sim::SyntheticStreet street = [] {
    sim::SyntheticStreetOptions o = testing::SensorStreetOptions();
    o.width = 640;
    o.height = 192;
    o.num_frames = 6;
    o.render_lidar = false;
    o.render_right = false;
    o.keypoints_per_frame = 0;
    return sim::GenerateStreet(o);
  }();
  return street;
}

struct StreetErrors {
  KeypointTrackerStats stats;
  std::vector<double> relative;  // per seeded frame and point, against the exact depth
  int on_textureless_road = 0;
  double Median() const {
    std::vector<double> v = relative;
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v.empty() ? 1.0 : v[v.size() / 2];
  }
};

StreetErrors TrackOnTheStreet(const KeypointTrackerOptions& options) {
  const sim::SyntheticStreet& street = TrackerStreet();
  StreetErrors e;
  const WorldKeypoints k = TrackKeypoints(street.sequence, options, &e.stats);
  EXPECT_TRUE(k.has_tracks);
  EXPECT_EQ(e.stats.num_points, k.size());
  for (const Frame& f : street.sequence.frames) {
    const auto it = k.points_by_image.find(f.name);
    if (it == k.points_by_image.end()) continue;
    for (int i : it->second) {
      const Eigen::Vector3d X = f.T_world_camera.inverse() * k.points[i];
      const Eigen::Vector2d p = f.camera.Project(X);
      const int x = static_cast<int>(std::lround(p.x())), y = static_cast<int>(std::lround(p.y()));
      if (x < 0 || y < 0 || x >= f.camera.width || y >= f.camera.height) continue;
      const float gt = street.depth[f.index](x, y);
      if (gt > 0) e.relative.push_back(std::abs(X.z() - gt) / gt);
      e.on_textureless_road +=
          street.labels[f.index](x, y) == static_cast<uint8_t>(sim::Label::kRoadTextureless);
    }
  }
  const KeypointTrackerStats& s = e.stats;
  std::printf(
      "tracker: %zu points of %zu tracks (%zu short, %zu small angle, %zu reprojection, %zu "
      "depth, %zu uncertain), mean length %.1f, seeding %.1f frames, median depth error %.4f, %d "
      "on the plain road\n",
      s.num_points, s.num_tracks, s.num_short, s.num_small_angle, s.num_reprojection, s.num_depth,
      s.num_uncertain, s.mean_track_length, s.mean_seeded_frames, e.Median(),
      e.on_textureless_road);
  return e;
}

TEST(KeypointTracker, TracksOnTheStreetMatchTheExactDepth) {
  const StreetErrors e = TrackOnTheStreet({});
  // Forward motion of 1 m per frame with f = 372 px over 6 frames: few points are certain to 1 %
  // (max_depth_sigma), and those are within a percent of the exact depth.
  EXPECT_GT(e.stats.num_points, 100u);
  EXPECT_GE(e.stats.mean_track_length, 3.0);
  EXPECT_LT(e.Median(), 0.015);
  // Like SLAM keypoints: (almost) none on the textureless road.
  EXPECT_LT(e.on_textureless_road, 0.02 * e.relative.size());
}

// The depth-uncertainty test is what keeps the error down: without it the points near the focus of
// expansion (little parallax) come in, more of them and less accurate.
TEST(KeypointTracker, TheDepthUncertaintyTestKeepsTheAccuratePoints) {
  KeypointTrackerOptions o;
  o.max_depth_sigma = 0;
  const StreetErrors all = TrackOnTheStreet(o);
  const StreetErrors certain = TrackOnTheStreet({});
  EXPECT_GT(all.relative.size(), certain.relative.size());
  EXPECT_LT(certain.Median(), 0.8 * all.Median());
  EXPECT_GT(certain.stats.num_uncertain, 0u);
  EXPECT_EQ(all.stats.num_uncertain, 0u);
}

TEST(KeypointTracker, StricterAngleKeepsFewerPoints) {
  const sim::SyntheticStreet& street = SensorStreet();
  KeypointTrackerOptions o;
  o.max_depth_sigma = 0;  // the angle alone
  KeypointTrackerStats loose, strict;
  TrackKeypoints(street.sequence, o, &loose);
  o.min_triangulation_angle_deg = 8;
  TrackKeypoints(street.sequence, o, &strict);
  EXPECT_LT(strict.num_points, loose.num_points);
  EXPECT_GT(strict.num_small_angle, loose.num_small_angle);
}

TEST(KeypointTracker, ProviderSeedsTheTrackedPoints) {
  const sim::SyntheticStreet& street = SensorStreet();
  // The shared street's 320 x 96 pixels (f = 186 px) leave few points certain to 1 %: 5 % here.
  TrackedKeypointSeedOptions o;
  o.tracker.max_depth_sigma = 0.05;
  auto provider = MakeTrackedKeypointSeedProvider(o);
  EXPECT_EQ(provider->name(), "tracked_keypoints");
  EXPECT_THROW(provider->Samples(street.sequence, 0), std::logic_error);
  provider->Prepare(street.sequence);
  const SeedResult r = provider->Compute(street.sequence, 4);
  EXPECT_GT(r.samples.size(), 50u);
  EXPECT_GE(r.map.NumSeeded(), 25u);
}

TEST(KeypointTracker, BadOptionsAndFramesWithoutImages) {
  KeypointTrackerOptions o;
  o.lk_window = 4;
  std::string error;
  EXPECT_FALSE(o.Check(&error));
  EXPECT_NE(error.find("lk_window"), std::string::npos);
  EXPECT_THROW(TrackKeypoints(SensorStreet().sequence, o), std::invalid_argument);
  Sequence seq = SensorStreet().sequence;
  seq.source = "imageless";
  seq.frames[1].image = ImageU8();
  try {
    TrackKeypoints(seq);
    ADD_FAILURE() << "no error for a frame without image";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("imageless"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("000001.png"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace urbanmvs::sensors
