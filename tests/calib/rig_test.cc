// The sensor rig: YAML round trip, validation messages, and the KITTI converters on the real
// calibration files (read, write back, compare digit for digit) and on malformed copies of them
// (each error names the file and the field).
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "test_data.h"
#include "urbanmvs/calib/kitti_rig.h"
#include "urbanmvs/calib/rig.h"
#include "urbanmvs/core/error.h"

namespace urbanmvs::calib {
namespace {

namespace fs = std::filesystem;

constexpr char kOdometry[] = "kitti_odometry_04";
constexpr char kRawDate[] = "kitti_raw_2011_09_26_drive_0009_f0-4/2011_09_26";
constexpr char kRawFiles[3][32] = {"calib_cam_to_cam.txt", "calib_velo_to_cam.txt",
                                   "calib_imu_to_velo.txt"};

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void WriteText(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
}

// KEY -> the rest of its line, verbatim.
std::map<std::string, std::string> Lines(const std::string& text) {
  std::map<std::string, std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    const size_t colon = line.find(':');
    if (colon != std::string::npos) lines[line.substr(0, colon)] = line.substr(colon + 1);
  }
  return lines;
}

// The message of the InputError that `f` throws ("" if it throws none).
template <class F>
std::string ErrorOf(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// `text` with the first occurrence of `from` replaced by `to`.
std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

Rig SmallRig() {
  Rig rig;
  RigSensor camera;
  camera.name = "cam2";
  camera.camera.width = 1226;
  camera.camera.height = 370;
  camera.camera.fx = camera.camera.fy = 707.0912;
  camera.camera.cx = 601.8873;
  camera.camera.cy = 183.1104;
  camera.T_parent_sensor.translation() = Eigen::Vector3d(-0.0599, 0.0003, -0.0062);
  camera.time_offset = 0.0125;
  rig.sensors.push_back(camera);
  RigSensor lidar;
  lidar.name = "velodyne";
  lidar.kind = SensorKind::kLidar;
  lidar.T_parent_sensor.linear() =
      Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  lidar.T_parent_sensor.translation() = Eigen::Vector3d(0.1, -0.2, 1.0 / 3);
  rig.sensors.push_back(lidar);
  RigSensor imu;
  imu.name = "oxts";
  imu.kind = SensorKind::kImu;
  imu.parent = "velodyne";
  imu.T_parent_sensor.translation() = Eigen::Vector3d(-0.8, 0.3, -0.8);
  rig.sensors.push_back(imu);
  RigSensor gnss = imu;
  gnss.name = "gps";
  gnss.kind = SensorKind::kGnss;
  gnss.parent = "oxts";
  gnss.time_offset = -0.5;
  rig.sensors.push_back(gnss);
  return rig;
}

TEST(Rig, YamlRoundTripKeepsEveryDouble) {
  const Rig rig = SmallRig();
  const Rig back = RigFromYaml(RigToYaml(rig), "mem.yaml");
  ASSERT_EQ(back.sensors.size(), rig.sensors.size());
  for (size_t i = 0; i < rig.sensors.size(); ++i) {
    const RigSensor& a = rig.sensors[i];
    const RigSensor& b = back.sensors[i];
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.kind, b.kind);
    EXPECT_EQ(a.parent, b.parent);
    EXPECT_EQ(a.time_offset, b.time_offset);
    EXPECT_TRUE(a.T_parent_sensor.matrix() == b.T_parent_sensor.matrix()) << a.name;
    if (a.kind == SensorKind::kCamera) {
      EXPECT_EQ(a.camera.fx, b.camera.fx);
      EXPECT_EQ(a.camera.cx, b.camera.cx);
      EXPECT_EQ(a.camera.width, b.camera.width);
    }
  }
  EXPECT_EQ(RigToYaml(back), RigToYaml(rig));
}

TEST(Rig, TransformsComposeAlongParents) {
  const Rig rig = SmallRig();
  const Pose T_rig_gps = rig.RigFromSensor("gps");
  const Pose expected = rig.sensors[1].T_parent_sensor * rig.sensors[2].T_parent_sensor *
                        rig.sensors[3].T_parent_sensor;
  EXPECT_LT((T_rig_gps.matrix() - expected.matrix()).cwiseAbs().maxCoeff(), 1e-15);
  const Pose T_cam_gps = rig.Transform("cam2", "gps");
  EXPECT_LT((T_cam_gps.matrix() - (rig.RigFromSensor("cam2").inverse() * T_rig_gps).matrix())
                .cwiseAbs()
                .maxCoeff(),
            1e-12);
  Rig moved = rig;
  Pose wanted = Pose::Identity();
  wanted.translation() = Eigen::Vector3d(0.5, 0.25, -1);
  moved.SetTransform("cam2", "velodyne", wanted);
  EXPECT_LT((moved.Transform("cam2", "velodyne").matrix() - wanted.matrix()).cwiseAbs().maxCoeff(),
            1e-12);
  // The IMU hangs from the LiDAR and moves with it.
  EXPECT_LT(
      (moved.Transform("velodyne", "oxts").matrix() - rig.Transform("velodyne", "oxts").matrix())
          .cwiseAbs()
          .maxCoeff(),
      1e-15);
}

TEST(Rig, ValidationNamesTheSensorAndField) {
  {
    Rig rig = SmallRig();
    rig.sensors[1].T_parent_sensor.linear()(0, 0) += 0.01;

    const std::string e = ErrorOf([&] { ValidateRig(rig); });
    EXPECT_NE(e.find("lidars[0] (velodyne).T_parent_sensor"), std::string::npos) << e;
    EXPECT_NE(e.find("not orthonormal"), std::string::npos) << e;
  }
  {
    Rig rig = SmallRig();
    rig.sensors[2].parent = "lidar";
    const std::string e = ErrorOf([&] { ValidateRig(rig); });
    EXPECT_NE(e.find("imus[0] (oxts).parent"), std::string::npos) << e;
    EXPECT_NE(e.find("'lidar'"), std::string::npos) << e;
  }
  {
    Rig rig = SmallRig();
    rig.sensors[1].parent = "gps";  // velodyne -> gps -> oxts -> velodyne
    EXPECT_NE(ErrorOf([&] { ValidateRig(rig); }).find("loops"), std::string::npos);
  }
  {
    Rig rig = SmallRig();
    rig.sensors[0].camera.fx = std::nan("");
    const std::string e = ErrorOf([&] { ValidateRig(rig); });
    EXPECT_NE(e.find("cameras[0] (cam2).fx"), std::string::npos) << e;
  }
  {
    Rig rig = SmallRig();
    rig.sensors[0].name = "velodyne";
    EXPECT_NE(ErrorOf([&] { ValidateRig(rig); }).find("used by another sensor"), std::string::npos);
  }
  const Rig rig = SmallRig();
  const std::string e = ErrorOf([&] { rig.Require("cam3", SensorKind::kCamera); });
  EXPECT_NE(e.find("missing camera 'cam3' (cameras: cam2)"), std::string::npos) << e;
}

TEST(Rig, YamlErrorsNameFileFieldAndLine) {
  const std::string yaml = RigToYaml(SmallRig());
  {
    const std::string e =
        ErrorOf([&] { RigFromYaml(Replace(yaml, "fx: 707.0912", "fx: abc"), "rig.yaml"); });
    EXPECT_NE(e.find("rig.yaml: cameras[0] (cam2).fx (line 6): expected a finite number, found "
                     "'abc'"),
              std::string::npos)
        << e;
  }
  {
    const std::string e =
        ErrorOf([&] { RigFromYaml(Replace(yaml, "fx: 707.0912", "fx: .nan"), "rig.yaml"); });
    EXPECT_NE(e.find("cameras[0] (cam2).fx"), std::string::npos) << e;
  }
  {
    const std::string e =
        ErrorOf([&] { RigFromYaml(Replace(yaml, "    fy: 707.0912\n", ""), "rig.yaml"); });
    EXPECT_NE(e.find("cameras[0] (cam2).fy"), std::string::npos) << e;
    EXPECT_NE(e.find("missing"), std::string::npos) << e;
  }
  {
    const std::string e = ErrorOf([&] { RigFromYaml(Replace(yaml, "fy:", "fyy:"), "rig.yaml"); });
    EXPECT_NE(e.find("fyy"), std::string::npos) << e;
    EXPECT_NE(e.find("unknown key"), std::string::npos) << e;
  }
  {
    const std::string e = ErrorOf([&] {
      RigFromYaml(Replace(yaml, "T_parent_sensor: [1, 0,", "T_parent_sensor: [0,"), "r");
    });
    EXPECT_NE(e.find("T_parent_sensor"), std::string::npos) << e;
    EXPECT_NE(e.find("found 11 values"), std::string::npos) << e;
  }
  const std::string e = ErrorOf([] { ReadRig("/nonexistent/rig.yaml"); });
  EXPECT_NE(e.find("/nonexistent/rig.yaml: cannot open"), std::string::npos) << e;
}

TEST(Rig, WriteIsAtomicAndReadsBack) {
  const std::string dir = testing::TempDir("calib_rig_write");
  const std::string path = dir + "/rig.yaml";
  WriteRig(path, SmallRig());
  const Rig back = ReadRig(path);
  EXPECT_EQ(back.source, path);
  EXPECT_EQ(RigToYaml(back), RigToYaml(SmallRig()));
  int files = 0;
  for (const auto& entry : fs::directory_iterator(dir)) files += entry.is_regular_file();
  EXPECT_EQ(files, 1);  // no temporary left behind
  Rig bad = SmallRig();
  bad.sensors[0].camera.width = 0;
  const std::string e = ErrorOf([&] { WriteRig(dir + "/bad.yaml", bad); });
  EXPECT_NE(e.find("bad.yaml: cameras[0] (cam2).width"), std::string::npos) << e;
  EXPECT_FALSE(fs::exists(dir + "/bad.yaml"));
}

TEST(KittiRig, OdometryRoundTripsExactly) {
  URBANMVS_REQUIRE_DATA(dir, kOdometry);
  const std::string original = dir + "/calib.txt";
  const Rig rig = ReadKittiOdometryRig(original, 1226, 370);
  EXPECT_EQ(rig.Names(SensorKind::kCamera).size(), 4u);
  // P2's offset: camera 2 sits at -K^-1 P2[:, 3] = (-0.0599, 0.0003, -0.0062) m in the rig.
  const Eigen::Vector3d t2 = rig.RigFromSensor("cam2").translation();
  EXPECT_NEAR(t2.x(), -4.688783e+01 / 7.070912e+02 + 6.018873e+02 * 6.203223e-03 / 7.070912e+02,
              1e-12);
  EXPECT_DOUBLE_EQ(t2.z(), -6.203223e-03);
  // calib.txt -> rig -> YAML -> rig -> calib.txt: the same bytes.
  const Rig via_yaml = RigFromYaml(RigToYaml(rig), "rig.yaml");
  const std::string out = testing::TempDir("calib_odometry_roundtrip") + "/calib.txt";
  WriteKittiOdometryRig(out, via_yaml);
  EXPECT_EQ(ReadText(out), ReadText(original));
}

TEST(KittiRig, RawRoundTripsEveryFieldOfTheRigExactly) {
  URBANMVS_REQUIRE_DATA(dir, kRawDate);
  const Rig rig = ReadKittiRawRig(dir);
  EXPECT_NE(rig.Find("velodyne"), nullptr);
  EXPECT_NE(rig.Find("oxts"), nullptr);
  EXPECT_EQ(rig.Require("cam2", SensorKind::kCamera).camera.width, 1242);
  const std::string out = testing::TempDir("calib_raw_roundtrip");
  WriteKittiRawRig(out, RigFromYaml(RigToYaml(rig), "rig.yaml"));
  // Every line written is the original's line for that key, character for character; the keys
  // the rig does not hold (unrectified intrinsics, calib_time, ...) are the only ones missing.
  int compared = 0;
  for (const char* name : kRawFiles) {
    const auto original = Lines(ReadText(dir + "/" + name));
    const auto written = Lines(ReadText(out + "/" + name));
    EXPECT_FALSE(written.empty()) << name;
    for (const auto& [key, values] : written) {
      ASSERT_TRUE(original.count(key)) << name << ": " << key;
      EXPECT_EQ(values, original.at(key)) << name << ": " << key;
      ++compared;
    }
  }
  EXPECT_EQ(compared, 4 * 2 + 1 + 2 + 2);  // S_rect_0k, P_rect_0k, R_rect_00; R, T; R, T
  // And the written files read back to the same rig.
  EXPECT_EQ(RigToYaml(ReadKittiRawRig(out)).substr(1), RigToYaml(rig).substr(1));
}

TEST(KittiRig, LidarCameraTransformMatchesTheDatasetReader) {
  URBANMVS_REQUIRE_DATA(dir, kOdometry);
  const Rig rig = ReadDatasetRig(dir);
  EXPECT_EQ(rig.Require("cam2", SensorKind::kCamera).camera.width, 1226);
  EXPECT_EQ(rig.Require("cam2", SensorKind::kCamera).camera.height, 370);
  const Pose T_cam0_velo = rig.Transform("cam0", "velodyne");
  EXPECT_DOUBLE_EQ(T_cam0_velo.translation().z(), -3.339968064433e-01);
}

// Malformed copies of the real files: each error names the file and the field.
class KittiRigErrors : public ::testing::Test {
 protected:
  std::string Odometry(const std::string& from, const std::string& to) {
    const std::string dir = testing::DataPath(kOdometry);
    const std::string path = testing::TempDir("calib_bad_odometry") + "/calib.txt";
    WriteText(path, Replace(ReadText(dir + "/calib.txt"), from, to));
    return ErrorOf([&] { ReadKittiOdometryRig(path, 1226, 370); });
  }
  std::string Raw(const std::string& file, const std::string& from, const std::string& to) {
    const std::string dir = testing::DataPath(kRawDate);
    const std::string out = testing::TempDir("calib_bad_raw");
    for (const char* name : kRawFiles) {
      std::string text = ReadText(dir + "/" + name);
      if (file == name) text = Replace(text, from, to);
      WriteText(out + "/" + name, text);
    }
    return ErrorOf([&] { ReadKittiRawRig(out); });
  }
};

TEST_F(KittiRigErrors, Odometry) {
  URBANMVS_REQUIRE_DATA(dir, kOdometry);
  std::string e = Odometry("P3:", "Q3:");
  EXPECT_NE(e.find("calib.txt: missing P3"), std::string::npos) << e;
  e = Odometry(" 6.203223000000e-03", "");
  EXPECT_NE(e.find("calib.txt: line 3 (P2): expected 12 numbers, found 11"), std::string::npos)
      << e;
  e = Odometry("1.178601000000e-01", "nan");
  EXPECT_NE(e.find("calib.txt: line 3 (P2): 'nan' is not a finite number"), std::string::npos) << e;
  e = Odometry("Tr: -1.857739385241e-03", "Tr: 0.5");
  EXPECT_NE(e.find("calib.txt: line 5 (Tr): not a rotation"), std::string::npos) << e;
  e = Odometry("P1: 7.070912000000e+02 0.000000000000e+00", "P1: 7.070912000000e+02 1.0");
  EXPECT_NE(e.find("line 2 (P1): not a rectified projection"), std::string::npos) << e;
  e = ErrorOf([] { ReadKittiOdometryRig("/nonexistent/calib.txt", 10, 10); });
  EXPECT_NE(e.find("/nonexistent/calib.txt: cannot open"), std::string::npos) << e;
}

TEST_F(KittiRigErrors, Raw) {
  URBANMVS_REQUIRE_DATA(dir, kRawDate);
  std::string e = Raw("calib_cam_to_cam.txt", "R_rect_00:", "R_rect_0:");
  EXPECT_NE(e.find("calib_cam_to_cam.txt: missing R_rect_00"), std::string::npos) << e;
  e = Raw("calib_cam_to_cam.txt", "S_rect_02: 1.242000e+03 3.750000e+02",
          "S_rect_02: 1.242000e+03");
  EXPECT_NE(e.find("calib_cam_to_cam.txt: line "), std::string::npos) << e;
  EXPECT_NE(e.find("(S_rect_02): expected 2 numbers, found 1"), std::string::npos) << e;
  e = Raw("calib_velo_to_cam.txt", "T: -4.069766e-03", "T: NaN");
  EXPECT_NE(e.find("calib_velo_to_cam.txt: line 3 (T): 'NaN' is not a finite number"),
            std::string::npos)
      << e;
  e = Raw("calib_imu_to_velo.txt", "R: 9.999976e-01", "R: 1.999976e+00");
  EXPECT_NE(e.find("calib_imu_to_velo.txt: line 2 (R): not a rotation"), std::string::npos) << e;
  e = Raw("calib_cam_to_cam.txt", "S_rect_01: 1.242000e+03", "S_rect_01: -1.242000e+03");
  EXPECT_NE(e.find("(S_rect_01): image size must be a positive"), std::string::npos) << e;
  const std::string empty = testing::TempDir("calib_missing_raw");
  e = ErrorOf([&] { ReadKittiRawRig(empty); });
  EXPECT_NE(e.find("calib_cam_to_cam.txt: cannot open"), std::string::npos) << e;
  e = ErrorOf([] { ReadDatasetRig("/nonexistent/drive"); });
  EXPECT_NE(e.find("/nonexistent/drive"), std::string::npos) << e;
}

}  // namespace
}  // namespace urbanmvs::calib
