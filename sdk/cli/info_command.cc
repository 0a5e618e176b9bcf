// urbanmvs info DATASET [--frames A:B]: what a recording holds, before anything is run on it:
// frames, image size and intrinsics, the motion between frames (a stopped car gives no parallax)
// and how much of each LiDAR scan lands in the reference image (the seeds and the evaluation ground
// truth).
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>

#include "args.h"
#include "urbanmvs/io/dataset.h"

namespace urbanmvs::cli {

namespace {

constexpr double kStoppedBaseline =
    0.05;                       // metres between frames below which the car counts as stopped
constexpr int kScanChunk = 32;  // frames whose scans are held in memory at once

const char kUsage[] =
    "usage: urbanmvs info DATASET [--frames A:B]\n"
    "\n"
    "Prints the frames of a KITTI odometry sequence folder or KITTI raw drive folder: image size "
    "and\n"
    "intrinsics, the baseline to the previous frame (metres; below 0.05 m marked 'stopped'), and "
    "per\n"
    "LiDAR scan the number of points and how many project into the reference image (in front of "
    "the\n"
    "camera and inside the image).\n"
    "\n"
    "  --frames A:B   frame numbers A to B inclusive (A: to the end, A for one frame; default "
    "all)\n";

// Points of `scan` in front of the camera and inside its image.
int CountInImage(const LidarScan& scan, const Pose& T_camera_lidar, const PinholeCamera& camera) {
  int count = 0;
  for (const Eigen::Vector4f& p : scan.points) {
    const Eigen::Vector3d x = T_camera_lidar * p.head<3>().cast<double>();
    if (x.z() <= 0) continue;
    const Eigen::Vector2d uv = camera.Project(x);
    count += camera.InImage(uv.x(), uv.y());
  }
  return count;
}

bool HasFolder(const std::string& dir, const std::string& name) {
  std::error_code ec;
  return std::filesystem::is_directory(std::filesystem::path(dir) / name, ec);
}

}  // namespace

int RunInfo(int argc, char** argv) {
  const Args args(argc, argv, {"frames"});
  if (args.Help()) {
    std::cout << kUsage;
    return 0;
  }
  if (args.Positional().size() != 1) throw UsageError("expected one DATASET folder (see --help)");
  const std::string path = args.Positional()[0];
  const auto [first, last] = args.GetRange("frames", {0, -1});

  io::DatasetOptions options;
  options.format = io::DetectDatasetFormat(path);
  options.first_frame = first;
  options.last_frame = last;
  options.load_images = false;
  const bool raw = options.format == io::DatasetFormat::kKittiRaw;
  options.load_right = io::HasRightCamera(path, options);
  const Sequence seq = io::ReadDataset(path, options);
  const bool has_lidar = HasFolder(path, raw ? "velodyne_points" : "velodyne");

  const Frame& f0 = seq.frames.front();
  const PinholeCamera& c = f0.camera;
  std::printf("dataset: %s (%s)\n", path.c_str(), raw ? "KITTI raw" : "KITTI odometry");
  std::printf("frames: %d (numbers %d to %d), image %dx%d\n", seq.size(), f0.index,
              seq.frames.back().index, c.width, c.height);
  std::printf("camera %d: fx %.4f fy %.4f cx %.4f cy %.4f (pixels, centres at integers)\n",
              options.camera, c.fx, c.fy, c.cx, c.cy);
  if (seq.HasRight()) {
    const Pose T_right_left = seq.right_frames[0].T_world_camera.inverse() * f0.T_world_camera;
    std::printf("stereo: camera %d, baseline %.4f m\n", options.camera + 1,
                T_right_left.translation().norm());
  }
  if (seq.has_lidar_extrinsic) {
    // Where the LiDAR sits in the camera's frame (x right, y down, z forward).
    const Eigen::Vector3d t = seq.T_camera_lidar.translation();
    std::printf(
        "LiDAR: at (%.3f, %.3f, %.3f) m in camera %d's frame (x right, y down, z ahead)%s\n", t.x(),
        t.y(), t.z(), options.camera, has_lidar ? "" : "; no scans in this folder");
  }

  std::printf("\n%7s  %-16s %9s %13s %13s %11s\n", "frame", "name", "time_s", "baseline_m",
              "lidar_points", "in_image");
  double sum_baseline = 0, min_baseline = 1e300, max_baseline = 0;
  int stopped = 0;
  long long sum_points = 0, sum_in_image = 0;
  for (int start = 0; start < seq.size(); start += kScanChunk) {
    const int end = std::min(seq.size(), start + kScanChunk);
    Sequence scans;
    if (has_lidar) {
      io::DatasetOptions chunk = options;
      chunk.first_frame = seq.frames[start].index;
      chunk.last_frame = seq.frames[end - 1].index;
      chunk.load_right = false;
      chunk.load_scans = true;
      scans = io::ReadDataset(path, chunk);
    }
    for (int i = start; i < end; ++i) {
      const Frame& f = seq.frames[i];
      std::string baseline = "-";
      if (i > 0) {
        const double d =
            (f.T_world_camera.translation() - seq.frames[i - 1].T_world_camera.translation())
                .norm();
        sum_baseline += d;
        min_baseline = std::min(min_baseline, d);
        max_baseline = std::max(max_baseline, d);
        char buffer[32];
        std::snprintf(buffer, sizeof(buffer), "%.3f", d);
        baseline = buffer;
        if (d < kStoppedBaseline) {
          baseline += " stopped";
          ++stopped;
        }
      }
      std::string points = "-", in_image = "-";
      if (has_lidar) {
        const LidarScan& scan = scans.scans[i - start];
        const int n = CountInImage(scan, seq.T_camera_lidar, f.camera);
        points = std::to_string(scan.points.size());
        in_image = std::to_string(n);
        sum_points += static_cast<long long>(scan.points.size());
        sum_in_image += n;
      }
      std::printf("%7d  %-16s %9.3f %13s %13s %11s\n", f.index, f.name.c_str(), f.timestamp,
                  baseline.c_str(), points.c_str(), in_image.c_str());
    }
  }
  std::printf("\n");
  if (seq.size() > 1) {
    std::printf(
        "baseline: mean %.3f m, min %.3f m, max %.3f m, %d of %d steps stopped (< %.2f m)\n",
        sum_baseline / (seq.size() - 1), min_baseline, max_baseline, stopped, seq.size() - 1,
        kStoppedBaseline);
  }
  if (has_lidar) {
    std::printf("LiDAR: mean %.0f points per scan, %.0f in image %d\n",
                double(sum_points) / seq.size(), double(sum_in_image) / seq.size(), options.camera);
  }
  return 0;
}

}  // namespace urbanmvs::cli
