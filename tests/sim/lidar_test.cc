// LiDAR sweeps against the analytic scene.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "street_fixture.h"
#include "urbanmvs/core/error.h"
#include "urbanmvs/sim/synthetic_street.h"

namespace urbanmvs::sim {
namespace {

using testing::SmallStreet;

constexpr double kRadToDeg = 180.0 / M_PI;

LidarModel ModelOf(const SyntheticStreetOptions& o) {
  LidarModel m;
  m.num_beams = o.lidar_num_beams;
  m.max_elevation = o.lidar_max_elevation;
  m.min_elevation = o.lidar_min_elevation;
  m.azimuth_step = o.lidar_azimuth_step;
  m.min_range = o.lidar_min_range;
  m.max_range = o.lidar_max_range;
  return m;
}

TEST(Lidar, SixtyFourRingsAtTheHdl64Elevations) {
  const SyntheticStreet& street = SmallStreet();
  const Sequence& seq = street.sequence;
  ASSERT_EQ(seq.scans.size(), 10u);
  ASSERT_EQ(street.scan_labels.size(), 10u);
  EXPECT_TRUE(seq.has_lidar_extrinsic);
  const LidarModel model = ModelOf(street.options);
  const LidarScan& scan = seq.scans[3];
  ASSERT_EQ(street.scan_labels[3].size(), scan.points.size());
  // 64 x 2000 firings; only the upper beams looking along the street into the sky miss.
  EXPECT_GT(scan.points.size(), 110000u);
  EXPECT_LE(scan.points.size(), 128000u);
  std::set<int> rings;
  double max_offset = 0;
  for (const Eigen::Vector4f& p : scan.points) {
    const double elevation = std::atan2(p.z(), std::hypot(p.x(), p.y())) * kRadToDeg;
    const double spacing = (model.max_elevation - model.min_elevation) / (model.num_beams - 1);
    const int beam = static_cast<int>(std::lround((model.max_elevation - elevation) / spacing));
    ASSERT_GE(beam, 0);
    ASSERT_LT(beam, 64);
    max_offset = std::max(max_offset, std::abs(elevation - BeamElevation(model, beam)));
    rings.insert(beam);
    EXPECT_GE(p.w(), 0.0f);
    EXPECT_LE(p.w(), 1.0f);
  }
  EXPECT_EQ(rings.size(), 64u);
  EXPECT_LT(max_offset,
            1e-3);  // degrees: noise is along the ray, the direction is exact (float points)
  EXPECT_NEAR(BeamElevation(model, 0), 2.0, 1e-12);
  EXPECT_NEAR(BeamElevation(model, 63), -24.8, 1e-12);
}

// Each point's range against the exact surface along its beam: within the 3-sigma truncation of the
// noise, with the requested standard deviation.
TEST(Lidar, RangesMatchTheAnalyticSurfaceWithinTheNoise) {
  const SyntheticStreet& street = SmallStreet();
  const Sequence& seq = street.sequence;
  const double sigma = street.options.lidar_range_noise;
  ASSERT_GT(sigma, 0);
  for (int k : {0, 9}) {
    const Pose T_world_lidar = seq.frames[k].T_world_camera * seq.T_camera_lidar;
    double sum = 0, sum2 = 0, max_error = 0, max_road_error = 0;
    int n = 0, road = 0, mismatched = 0;
    for (size_t i = 0; i < seq.scans[k].points.size(); ++i) {
      const Eigen::Vector3d p = seq.scans[k].points[i].head<3>().cast<double>();
      const double range = p.norm();
      const Eigen::Vector3d dir = T_world_lidar.linear() * (p / range);
      SurfaceHit hit;
      ASSERT_TRUE(street.scene.Intersect(T_world_lidar.translation(), dir, 1e9, &hit));
      // The float point's direction may graze past a silhouette that the exact beam hit.
      if (hit.label != street.scan_labels[k][i]) {
        ++mismatched;
        continue;
      }
      const double error = range - hit.t;
      sum += error;
      sum2 += error * error;
      max_error = std::max(max_error, std::abs(error));
      ++n;
      if (hit.label == Label::kRoad || hit.label == Label::kRoadTextureless) {
        // Analytic: the world point is on the plane y = road_y, off by the range error times
        // |dir.y|.
        const Eigen::Vector3d world = T_world_lidar * p;
        max_road_error =
            std::max(max_road_error, std::abs(world.y() - street.scene.layout().road_y) -
                                         3 * sigma * std::abs(dir.y()));
        ++road;
      }
    }
    const double mean = sum / n, std_dev = std::sqrt(sum2 / n - mean * mean);
    EXPECT_LE(max_error, 3 * sigma + 1e-4) << "frame " << k;  // + float rounding of ~40 m
    EXPECT_GT(max_error, 2.5 * sigma) << "frame " << k;       // the tails are used
    EXPECT_NEAR(mean, 0.0, 4 * sigma / std::sqrt(n)) << "frame " << k;
    // A normal truncated at 3 sigma has a standard deviation of 0.9865 sigma.
    EXPECT_NEAR(std_dev, 0.9865 * sigma, 0.02 * sigma) << "frame " << k;
    EXPECT_GT(road, 30000) << "frame " << k;
    EXPECT_LT(mismatched, n / 1000) << "frame " << k;
    EXPECT_LT(max_road_error, 1e-5) << "frame " << k;
  }
}

// The LiDAR sits 0.3 m above and 0.27 m behind the camera, so it sees surfaces the camera does not
// (behind poles and signs, over their tops): such points exist and their camera rays hit something
// nearer.
TEST(Lidar, SomePointsAreOccludedFromTheCamera) {
  const SyntheticStreet& street = SmallStreet();
  const Sequence& seq = street.sequence;
  int in_image = 0, occluded = 0;
  for (int k = 0; k < seq.size(); ++k) {
    const Frame& frame = seq.frames[k];
    for (const Eigen::Vector4f& q : seq.scans[k].points) {
      const Eigen::Vector3d p = seq.T_camera_lidar * q.head<3>().cast<double>();
      if (p.z() < 1.0) continue;
      const Eigen::Vector2d uv = frame.camera.Project(p);
      if (!frame.camera.InImage(uv.x(), uv.y())) continue;
      ++in_image;
      const Eigen::Vector3d world = frame.T_world_camera * p;
      const Eigen::Vector3d origin = frame.T_world_camera.translation();
      SurfaceHit hit;
      if (street.scene.Intersect(origin, (world - origin).normalized(),
                                 0.9 * (world - origin).norm(), &hit)) {
        ++occluded;
      }
    }
  }
  EXPECT_GT(in_image, 100000);
  EXPECT_GT(occluded, 50);
  EXPECT_LT(occluded, in_image / 20);  // a small fraction, as in KITTI
}

TEST(Lidar, ReflectanceComesFromTheTexture) {
  const SyntheticStreet& street = SmallStreet();
  const LidarScan& scan = street.sequence.scans[0];
  const std::vector<Label>& labels = street.scan_labels[0];
  int plain = 0;
  double min_textured = 1, max_textured = 0;
  for (size_t i = 0; i < scan.points.size(); ++i) {
    if (labels[i] == Label::kRoadTextureless) {
      EXPECT_NEAR(scan.points[i].w(), 0.36, 1e-6);  // the plain road's albedo
      ++plain;
    } else if (labels[i] == Label::kRoad) {
      min_textured = std::min<double>(min_textured, scan.points[i].w());
      max_textured = std::max<double>(max_textured, scan.points[i].w());
    }
  }
  EXPECT_GT(plain, 100);
  EXPECT_GT(max_textured - min_textured, 0.3);  // asphalt, sidewalk slabs, white lane markings
}

TEST(Lidar, RangeLimitsAndNoiselessScans) {
  const Scene& scene = SmallStreet().scene;
  LidarModel model;
  model.azimuth_step = 1.0;
  model.range_noise = 0;
  model.max_range = 15.0;
  model.min_range = 5.0;
  const Pose T_world_lidar = StreetCameraFromLidar(SmallStreet().options);
  const LidarScan scan = SimulateLidarScan(scene, T_world_lidar, model);
  ASSERT_GT(scan.points.size(), 1000u);
  for (const Eigen::Vector4f& p : scan.points) {
    EXPECT_GE(p.head<3>().norm(), 5.0f - 1e-4f);
    EXPECT_LE(p.head<3>().norm(), 15.0f + 1e-4f);
  }
  model.max_range = 5.0;
  std::string error;
  EXPECT_FALSE(model.Check(&error));
  EXPECT_EQ(error, "max_range: must be finite and > min_range (is 5)");
  EXPECT_THROW(SimulateLidarScan(scene, T_world_lidar, model), InputError);
}

}  // namespace
}  // namespace urbanmvs::sim
