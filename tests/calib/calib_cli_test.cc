// `urbanmvs calib`: the built executable run on KITTI odometry 04 (a few frames, skipped without
// the data) and on bad input: its help, the refined rig it writes, the exit code of `check` for
// the true and for a perturbed extrinsic, and one-line errors naming the file and the field.
#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "calib_test_util.h"
#include "test_data.h"
#include "urbanmvs/calib/rig.h"

namespace urbanmvs::calib {
namespace {

namespace fs = std::filesystem;

struct RunResult {
  int code = -1;
  std::string output;  // stdout and stderr
};

RunResult Urbanmvs(const std::string& args) {
  RunResult run;
  const std::string command = std::string(URBANMVS_BINARY) + " " + args + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return run;
  char buffer[4096];
  for (size_t n; (n = fread(buffer, 1, sizeof(buffer), pipe)) > 0;) run.output.append(buffer, n);
  const int status = pclose(pipe);
  run.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A KITTI odometry folder whose images, poses and scans are links to the real ones and whose
// calib.txt is `calib` (never a copy of the data).
std::string LinkedDataset(const std::string& name, const std::string& calib) {
  const std::string data = ::urbanmvs::testing::DataPath("kitti_odometry_04");
  const std::string dir = ::urbanmvs::testing::TempDir(name);
  for (const char* sub : {"image_2", "image_3", "velodyne", "poses", "times.txt"}) {
    fs::create_symlink(fs::path(data) / sub, fs::path(dir) / sub);
  }
  std::ofstream(dir + "/calib.txt") << calib;
  return dir;
}

// calib.txt with Tr replaced by `T_cam0_velo`.
std::string CalibWithTr(const std::string& calib, const Pose& T) {
  std::istringstream in(calib);
  std::string out;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("Tr:", 0) == 0) {
      line = "Tr:";
      char number[32];
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 4; ++c) {
          std::snprintf(number, sizeof(number), " %.12e", T.matrix()(r, c));
          line += number;
        }
      }
    }
    out += line + "\n";
  }
  return out;
}

Pose ReadTr(const std::string& calib) {
  const size_t at = calib.find("Tr:");
  std::istringstream in(calib.substr(at + 3));
  Pose T = Pose::Identity();
  for (int i = 0; i < 12; ++i) in >> T.matrix()(i / 4, i % 4);
  return T;
}

TEST(CalibCli, HelpAndUsageErrors) {
  RunResult r = Urbanmvs("calib --help");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.output.find("urbanmvs calib refine-lidar DATASET"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("--max-score"), std::string::npos);
  r = Urbanmvs("--help");
  EXPECT_NE(r.output.find("calib"), std::string::npos);
  r = Urbanmvs("calib calibrate /tmp");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("unknown subcommand 'calibrate'"), std::string::npos) << r.output;
  r = Urbanmvs("calib check /tmp --max-score -1");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("--max-score"), std::string::npos) << r.output;
}

TEST(CalibCli, MissingDatasetIsOneLineNamingIt) {
  const RunResult r = Urbanmvs("calib check /nonexistent/drive");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.output.find("urbanmvs calib: error: /nonexistent/drive"), std::string::npos)
      << r.output;
}

TEST(CalibCli, CorruptCalibNamesFileAndField) {
  URBANMVS_REQUIRE_DATA(data, "kitti_odometry_04");
  std::string calib = ReadText(data + "/calib.txt");
  calib.replace(calib.find("Tr: -1.857739385241e-03"), 23, "Tr: nan");
  const std::string dir = LinkedDataset("calib_cli_corrupt", calib);
  const RunResult r = Urbanmvs("calib refine-lidar " + dir);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.output.find(dir + "/calib.txt: line 5 (Tr): 'nan' is not a finite number"),
            std::string::npos)
      << r.output;
}

TEST(CalibCli, BadConfigKeyIsAnError) {
  URBANMVS_REQUIRE_DATA(data, "kitti_odometry_04");
  const std::string config = ::urbanmvs::testing::TempDir("calib_cli_config") + "/c.yaml";
  std::ofstream(config) << "calib:\n  max_scan: 3\n";
  const RunResult r = Urbanmvs("calib check " + data + " --config " + config);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.output.find("calib.max_scan"), std::string::npos) << r.output;
}

// The check passes KITTI's extrinsic and refuses one off by 1 degree / 5 cm; refine-lidar writes
// a rig whose LiDAR's pitch moved back to KITTI's, and holds the axis the drive does not show.
TEST(CalibCli, CheckAndRefineOnKitti) {
  URBANMVS_REQUIRE_DATA(data, "kitti_odometry_04");
  const std::string config = ::urbanmvs::testing::TempDir("calib_cli_kitti") + "/c.yaml";
  std::ofstream(config) << "calib:\n  max_scans: 6\n";
  const std::string flags = " --frames 0:20 --config " + config;
  RunResult r = Urbanmvs("calib check " + data + flags);
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("OK: score"), std::string::npos) << r.output;

  const std::string calib = ReadText(data + "/calib.txt");
  const Pose truth = ReadTr(calib);
  // 1 degree of pitch and 5 cm to the right, in camera axes (the check sees pitch and roll best:
  // KITTI's extrinsic scores 0.126 here, a degree of yaw with 5 cm 0.136, below the default
  // --max-score).
  Pose wrong = truth;
  wrong.linear() =
      Eigen::AngleAxisd(1 * testing::kDegree, Eigen::Vector3d::UnitX()).toRotationMatrix() *
      truth.linear();
  wrong.translation().x() += 0.05;
  const std::string dir = LinkedDataset("calib_cli_perturbed", CalibWithTr(calib, wrong));
  r = Urbanmvs("calib check " + dir + flags);
  EXPECT_EQ(r.code, 3) << r.output;
  EXPECT_NE(r.output.find("FAIL: score"), std::string::npos) << r.output;

  const std::string out = dir + "/rig.yaml";
  r = Urbanmvs("calib refine-lidar " + dir + flags + " --out " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("rot x (right)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("wrote " + out), std::string::npos) << r.output;
  const Rig rig = ReadRig(out);
  const Eigen::Matrix<double, 6, 1> after =
      ExtrinsicDifference(rig.Transform("cam0", "velodyne"), truth);
  // The pitch comes back; x, which these frames do not show (its cost rises 0.1 % over 5 cm), is
  // reported as not observable and keeps its 5 cm. The yaw, which trades against x here (its
  // pull 0.37 step per step, under calib.max_coupling), follows the held x by about half a
  // degree: measured -0.54 deg (docs/BENCHMARKS.md).
  EXPECT_LT(std::abs(after(0)), 0.2 * testing::kDegree);
  EXPECT_NEAR(after(3), 0.05, 1e-9);
  const size_t row = r.output.find("trans x (right)");
  ASSERT_NE(row, std::string::npos) << r.output;
  EXPECT_NE(r.output.substr(row, 80).find("no (held)"), std::string::npos) << r.output;
}

// A degree of yaw (either way) scores under the default --max-score on KITTI odometry 04 (0.141),
// but the per-axis profile puts the yaw beyond the sampled half degree, and check refuses it.
// Measured on frames 0-20 with 6 scans: also +10 cm along x is refused; -10 cm along x is not
// (the drive hardly shows x: its cost changes by 1-2 % over +-5 cm), nor z (below 1 %).
TEST(CalibCli, CheckRefusesADegreeOfYawThatTheScoreMisses) {
  URBANMVS_REQUIRE_DATA(data, "kitti_odometry_04");
  const std::string config = ::urbanmvs::testing::TempDir("calib_cli_yaw") + "/c.yaml";
  std::ofstream(config) << "calib:\n  max_scans: 6\n";
  const std::string flags = " --frames 0:20 --config " + config;
  for (const char* yaw : {"0,1,0,0,0,0", "0,-1,0,0,0,0"}) {
    const RunResult r = Urbanmvs("calib check " + data + flags + " --perturb " + yaw);
    EXPECT_EQ(r.code, 3) << r.output;
    EXPECT_NE(r.output.find("FAIL: the images put rot y (down)"), std::string::npos) << r.output;
  }
}

// Drive 0013 as ../shared holds it has no right camera: check scores against the neighbouring
// frames, says so, and prints where the images put each axis; --perturb moves the extrinsic first.
TEST(CalibCli, CheckWithoutRightCameraAndPerturbed) {
  URBANMVS_REQUIRE_DATA(data,
                        "kitti_raw_2011_09_26_drive_0013_f0-59/2011_09_26/"
                        "2011_09_26_drive_0013_sync");
  const std::string config = ::urbanmvs::testing::TempDir("calib_cli_0013") + "/c.yaml";
  std::ofstream(config) << "calib:\n  max_scans: 6\n";
  const std::string flags = " --frames 10:30 --config " + config;
  RunResult r = Urbanmvs("calib check " + data + flags);
  EXPECT_TRUE(r.code == 0 || r.code == 3) << r.output;
  EXPECT_NE(r.output.find("no right camera: scoring against the neighbouring frames alone"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("rot x (right)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("trans z"), std::string::npos) << r.output;

  // A degree of pitch: the profile puts rot x a degree back (beyond the sampled half degree).
  r = Urbanmvs("calib check " + data + flags + " --perturb 1,0,0,0,0,0");
  EXPECT_EQ(r.code, 3) << r.output;
  EXPECT_NE(r.output.find("perturbed by rotation (1, 0, 0) deg"), std::string::npos) << r.output;
  const size_t row = r.output.find("rot x (right)");
  ASSERT_NE(row, std::string::npos) << r.output;
  EXPECT_NE(r.output.substr(row, 40).find("< -0.50 deg"), std::string::npos) << r.output;

  for (const char* bad : {"1,2,3", "1,0,0,0,0,0,0", "a,0,0,0,0,0", "100,0,0,0,0,0"}) {
    r = Urbanmvs("calib check " + data + flags + " --perturb " + bad);
    EXPECT_EQ(r.code, 2) << bad << ": " << r.output;
    EXPECT_NE(r.output.find("--perturb"), std::string::npos) << r.output;
  }
}

// The drive-0009 sample (OXTS poses, a right camera): refine-lidar compares the scans with their
// stereo partners alone and says so, and reports per axis whether the drive shows it; the axes it
// does not show keep KITTI's value (measured: x and z, docs/BENCHMARKS.md).
TEST(CalibCli, RefineWithGnssPosesReportsObservability) {
  URBANMVS_REQUIRE_DATA(data,
                        "kitti_raw_2011_09_26_drive_0009_f0-4/2011_09_26/"
                        "2011_09_26_drive_0009_sync");
  const RunResult r = Urbanmvs("calib refine-lidar " + data);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("poses from GPS/IMU and a right camera: the scans are compared with 0 "
                          "neighbouring frames"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("observable"), std::string::npos) << r.output;
  const size_t row = r.output.find("trans z (forward)");
  ASSERT_NE(row, std::string::npos) << r.output;
  const std::string line = r.output.substr(row, r.output.find('\n', row) - row);
  EXPECT_NE(line.find(" 0.00 "), std::string::npos) << line;
  EXPECT_NE(line.find("no (held)"), std::string::npos) << line;
}

}  // namespace
}  // namespace urbanmvs::calib
