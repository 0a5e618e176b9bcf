// Latitude/longitude -> UTM against published values, the inverse, convergence and scale against
// finite differences, Autoware's files, and the georeferenced map frame of a real KITTI raw drive.
#include <cmath>
#include <random>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "test_data.h"
#include "urbanmvs/core/error.h"
#include "urbanmvs/io/kitti_raw.h"
#include "urbanmvs/map/geodesy.h"
#include "urbanmvs/map/map_frame.h"
#include "urbanmvs/map/map_metadata.h"

namespace urbanmvs::map {
namespace {

constexpr double kDeg = M_PI / 180.0;

TEST(Utm, PublishedValues) {
  // GeographicLib's GeoConvert manual: 33.3 44.4 <-> 38n 444140.54 3684706.36.
  UtmCoordinate u = LatLonToUtm(33.3, 44.4);
  EXPECT_EQ(u.zone, 38);
  EXPECT_TRUE(u.north);
  EXPECT_NEAR(u.easting, 444140.54, 0.005);
  EXPECT_NEAR(u.northing, 3684706.36, 0.005);
  // AGI STK's Convert MapGridPoint example: 33.5 74.75 -> 43S 476779 3706747 (whole metres).
  u = LatLonToUtm(33.5, 74.75);
  EXPECT_EQ(u.zone, 43);
  EXPECT_NEAR(u.easting, 476779, 0.5);
  EXPECT_NEAR(u.northing, 3706747, 0.5);
  // Wikipedia's UTM article: the CN Tower, 43 38' 33.24" N 79 23' 13.7" W -> 17T 630084 4833438
  // (grid values truncated to the metre; 0.05" of longitude is 1.1 m).
  u = LatLonToUtm(43 + 38 / 60.0 + 33.24 / 3600.0, -(79 + 23 / 60.0 + 13.7 / 3600.0));
  EXPECT_EQ(u.zone, 17);
  EXPECT_NEAR(u.easting, 630084.5, 1.6);
  EXPECT_NEAR(u.northing, 4833438.5, 0.65);
  // On a central meridian at the equator: the false easting, no convergence, scale k0.
  u = LatLonToUtm(0.0, 3.0);
  EXPECT_EQ(u.zone, 31);
  EXPECT_NEAR(u.easting, 500000.0, 1e-6);
  EXPECT_NEAR(u.northing, 0.0, 1e-6);
  EXPECT_NEAR(u.convergence_deg, 0.0, 1e-12);
  EXPECT_NEAR(u.scale, 0.9996, 1e-12);
  // The southern hemisphere mirrors the northern one about the equator (10,000 km false northing).
  u = LatLonToUtm(-33.3, 44.4);
  EXPECT_FALSE(u.north);
  EXPECT_NEAR(u.easting, 444140.54, 0.005);
  EXPECT_NEAR(u.northing, 10000000.0 - 3684706.36, 0.005);
}

TEST(Utm, Zones) {
  EXPECT_EQ(UtmZone(8.437), 32);  // Karlsruhe, the KITTI recordings
  EXPECT_EQ(UtmZone(-79.39), 17);
  EXPECT_EQ(UtmZone(-180.0), 1);
  EXPECT_EQ(UtmZone(179.999), 60);
  EXPECT_EQ(UtmZone(180.0), 1);                      // the same meridian as -180
  EXPECT_EQ(LatLonToUtm(49.0, 8.437, 33).zone, 33);  // a forced neighbouring zone
  EXPECT_THROW(LatLonToUtm(85.0, 0.0), InputError);
  EXPECT_THROW(LatLonToUtm(NAN, 0.0), InputError);
  EXPECT_THROW(UtmToLatLon(61, true, 500000, 0), InputError);
}

TEST(Utm, InverseRoundTrip) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> lat(-79.9, 83.9), lon(-180.0, 180.0);
  double worst = 0;
  for (int i = 0; i < 2000; ++i) {
    const double la = lat(rng), lo = lon(rng);
    const UtmCoordinate u = LatLonToUtm(la, lo);
    const GeoPoint g = UtmToLatLon(u.zone, u.north, u.easting, u.northing);
    worst = std::max(
        {worst, std::abs(g.latitude - la), std::abs(std::remainder(g.longitude - lo, 360.0))});
  }
  EXPECT_LT(worst, 1e-9);  // degrees: 0.1 mm
}

TEST(Utm, ConvergenceAndScaleMatchFiniteDifferences) {
  for (const auto& [la, lo] :
       {std::pair{49.0093, 8.4371}, std::pair{-35.0, 150.7}, std::pair{60.0, 29.0}}) {
    const UtmCoordinate u = LatLonToUtm(la, lo);
    // A step north along the meridian: its grid bearing is -convergence.
    const double step = 1e-5;
    const UtmCoordinate n = LatLonToUtm(la + step, lo, u.zone);
    const double bearing = std::atan2(n.easting - u.easting, n.northing - u.northing) / kDeg;
    EXPECT_NEAR(bearing, -u.convergence_deg, 1e-6) << la << " " << lo;
    // Grid distance over true distance (the meridian arc of WGS84) is the scale.
    const double a = 6378137.0, f = 1 / 298.257223563, e2 = f * (2 - f);
    const double s = std::sin(la * kDeg);
    const double meridian_radius = a * (1 - e2) / std::pow(1 - e2 * s * s, 1.5);
    const double grid = std::hypot(n.easting - u.easting, n.northing - u.northing);
    EXPECT_NEAR(grid / (meridian_radius * step * kDeg), u.scale, 1e-7);
  }
  // East of the central meridian in the north, grid north is clockwise from true north.
  EXPECT_GT(LatLonToUtm(49.0, 10.0).convergence_deg, 0.0);
  EXPECT_NEAR(LatLonToUtm(49.0, 10.0).convergence_deg,
              std::atan(std::tan(1 * kDeg) * std::sin(49 * kDeg)) / kDeg, 2e-3);
  // UtmGridFromEnu turns ENU north onto that bearing.
  const Pose R = UtmGridFromEnu({49.0, 10.0, 0.0});
  const Eigen::Vector3d north = R * Eigen::Vector3d::UnitY();
  EXPECT_NEAR(std::atan2(north.x(), north.y()) / kDeg, -LatLonToUtm(49.0, 10.0).convergence_deg,
              1e-12);
}

TEST(MapFiles, PointcloudMapMetadataInAutowaresLayout) {
  const std::string yaml =
      PointcloudMapMetadataYaml(20.0, {{"0_0.pcd", {0, 0}}, {"-1_2.pcd", {-1, 2}}});
  EXPECT_EQ(yaml,
            "x_resolution: 20.0\n"
            "y_resolution: 20.0\n"
            "0_0.pcd: [0.0, 0.0]  # 0.0 <= x < 20.0, 0.0 <= y < 20.0\n"
            "-1_2.pcd: [-20.0, 40.0]  # -20.0 <= x < 0.0, 40.0 <= y < 60.0\n");
  const YAML::Node node = YAML::Load(yaml);
  EXPECT_EQ(node["x_resolution"].as<double>(), 20.0);
  EXPECT_EQ(node["-1_2.pcd"][0].as<double>(), -20.0);
  EXPECT_EQ(node["-1_2.pcd"][1].as<double>(), 40.0);
}

TEST(MapFiles, ProjectorInfo) {
  const YAML::Node local = YAML::Load(MapProjectorInfoYaml(LocalMapFrame(WorldUp::kMinusY)));
  EXPECT_EQ(local["projector_type"].as<std::string>(), "Local");
  const MapFrame geo =
      GeoreferencedMapFrame({49.009347760599, 8.4371344308375, 114.45}, Pose::Identity());
  const YAML::Node node = YAML::Load(MapProjectorInfoYaml(geo));
  EXPECT_EQ(node["projector_type"].as<std::string>(), "LocalCartesianUTM");
  EXPECT_EQ(node["vertical_datum"].as<std::string>(), "WGS84");
  EXPECT_NEAR(node["map_origin"]["latitude"].as<double>(), 49.009347760599, 1e-10);
  EXPECT_NEAR(node["map_origin"]["longitude"].as<double>(), 8.4371344308375, 1e-10);
  EXPECT_NEAR(node["map_origin"]["altitude"].as<double>(), 114.45, 1e-4);
}

TEST(MapFrame, KittiRawDriveMatchesUtmOfItsOxts) {
  URBANMVS_REQUIRE_DATA(root, "kitti_raw_2011_09_26_drive_0009_f0-4");
  const std::string date = root + "/2011_09_26";
  const std::string drive = date + "/2011_09_26_drive_0009_sync";
  io::KittiRawOptions options;
  options.load_images = false;
  const Sequence seq = io::ReadKittiRaw(drive, options);
  const io::KittiRawCalib calib = io::ReadKittiRawCalib(date);
  const Pose T_cam_imu = calib.T_camk_imu(options.camera);
  std::vector<io::OxtsRecord> oxts;
  for (int k = 0; k < seq.size(); ++k) {
    char name[32];
    std::snprintf(name, sizeof(name), "%010d.txt", seq.frames[k].index);
    oxts.push_back(io::ReadOxtsRecord(drive + "/oxts/data/" + name));
  }
  const io::OxtsRecord& o0 = oxts[0];
  const MapFrame frame =
      GeoreferencedMapFrameFromImu({o0.lat, o0.lon, o0.alt}, o0.roll, o0.pitch, o0.yaw,
                                   seq.frames[0].T_world_camera * T_cam_imu);
  const UtmCoordinate origin = LatLonToUtm(o0.lat, o0.lon);
  EXPECT_EQ(origin.zone, 32);
  double travelled = 0;
  for (int k = 0; k < seq.size(); ++k) {
    // Where the map frame puts the IMU, and where UTM puts its GNSS fix.
    const Eigen::Vector3d p =
        (frame.T_map_world * seq.frames[k].T_world_camera * T_cam_imu).translation();
    const UtmCoordinate u = LatLonToUtm(oxts[k].lat, oxts[k].lon, origin.zone);
    const Eigen::Vector3d expected(u.easting - origin.easting, u.northing - origin.northing,
                                   oxts[k].alt - o0.alt);
    travelled = expected.head<2>().norm();
    // The devkit's poses come from a spherical Mercator: 0.2 % of the distance off the ellipsoid.
    EXPECT_NEAR((p - expected).head<2>().norm(), 0.0, 0.003 * travelled + 1e-3) << "frame " << k;
    EXPECT_NEAR(p.z(), expected.z(), 1e-3) << "frame " << k;
  }
  EXPECT_GT(travelled, 2.0);  // the drive moves: the check above is not vacuous
}

}  // namespace
}  // namespace urbanmvs::map
