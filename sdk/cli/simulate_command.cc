// urbanmvs simulate OUT [--frames N] [--width W --height H] [--seed S] ...: the built-in synthetic
// street written as a KITTI odometry folder with exact ground truth, the default input of every
// other command.
#include <cstdio>
#include <iostream>
#include <string>

#include "args.h"
#include "urbanmvs/core/timer.h"
#include "urbanmvs/sim/street_io.h"
#include "urbanmvs/sim/synthetic_street.h"

namespace urbanmvs::cli {

namespace {

const char kUsage[] =
    "usage: urbanmvs simulate OUT [--frames N] [--width W --height H] [--seed S] [options]\n"
    "\n"
    "Renders the synthetic street (buildings, poles, signs, a textured road with a plain\n"
    "stretch and a plain white wall) and writes it to OUT in the KITTI odometry layout:\n"
    "calib.txt, poses/00.txt, times.txt, image_2/, image_3/ (stereo partner), velodyne/\n"
    "(64-beam scans), plus the exact ground truth depth_gt/ (16-bit PNG, depth * 256),\n"
    "labels_gt/ (0 sky, 1 road, 2 plain road, 3 facade, 4 white wall, 5 pole, 6 sign) and\n"
    "the SLAM-like keypoints as a COLMAP model in colmap_sparse/.\n"
    "\n"
    "  --frames N          number of frames (default 10)\n"
    "  --width W           image width, pixels (default 1242; KITTI's field of view)\n"
    "  --height H          image height, pixels (default 375)\n"
    "  --seed S            random seed of the layout, textures and noise (default 1)\n"
    "  --spacing M         metres driven per frame (default 1.0)\n"
    "  --supersampling K   K x K samples per pixel (default 3)\n"
    "  --noise SIGMA       image noise, grey levels (default 1.0)\n"
    "  --keypoints N       keypoints detected per frame (default 300; 0 = none)\n"
    "  --lateral M         lateral weave amplitude, metres (default 0)\n"
    "  --yaw DEG           yaw weave amplitude, degrees (default 0)\n"
    "  --grey              grey instead of RGB images\n"
    "  --no-right          no stereo partner (image_3/)\n"
    "  --no-lidar          no LiDAR scans (velodyne/)\n"
    "  --normals           also write normal_gt/ (camera-frame unit normals, 3-channel PFM)\n";

}  // namespace

int RunSimulate(int argc, char** argv) {
  const Args args(argc, argv,
                  {"frames", "width", "height", "seed", "spacing", "supersampling", "noise",
                   "keypoints", "lateral", "yaw"},
                  {"grey", "no-right", "no-lidar", "normals"});
  if (args.Help()) {
    std::cout << kUsage;
    return 0;
  }
  if (args.Positional().size() != 1) throw UsageError("expected one OUT folder (see --help)");
  const std::string out = args.Positional()[0];

  sim::SyntheticStreetOptions options;
  options.num_frames = args.GetInt("frames", options.num_frames);
  options.width = args.GetInt("width", options.width);
  options.height = args.GetInt("height", options.height);
  if (args.Has("seed")) {
    const int seed = args.GetInt("seed", 1);
    if (seed < 0) throw UsageError("--seed: must be >= 0");
    options.seed = static_cast<uint64_t>(seed);
  }
  options.frame_spacing = args.GetDouble("spacing", options.frame_spacing);
  options.supersampling = args.GetInt("supersampling", options.supersampling);
  options.image_noise_sigma = args.GetDouble("noise", options.image_noise_sigma);
  options.keypoints_per_frame = args.GetInt("keypoints", options.keypoints_per_frame);
  options.lateral_amplitude = args.GetDouble("lateral", options.lateral_amplitude);
  options.yaw_amplitude = args.GetDouble("yaw", options.yaw_amplitude);
  options.color = !args.Has("grey");
  options.render_right = !args.Has("no-right");
  options.render_lidar = !args.Has("no-lidar");
  std::string error;
  if (!options.Check(&error)) throw UsageError(error);

  Timer timer;
  const sim::SyntheticStreet street = sim::GenerateStreet(options);
  const double generate_seconds = timer.Seconds();
  timer.Restart();
  sim::StreetWriteOptions write;
  write.normals = args.Has("normals");
  sim::WriteStreet(out, street, write);
  const double write_seconds = timer.Seconds();

  const sim::StreetSummary s = sim::Summarize(street);
  std::printf("synthetic street (seed %llu) -> %s\n", static_cast<unsigned long long>(options.seed),
              out.c_str());
  std::printf("frames: %d, %dx%d %s%s, %.2f m apart\n", s.num_frames, s.width, s.height,
              options.color ? "RGB" : "grey", s.has_right ? " + stereo partner (0.54 m)" : "",
              options.frame_spacing);
  if (options.render_lidar) {
    std::printf("lidar: %d beams, %.0f points per scan (min %zu, max %zu)\n",
                options.lidar_num_beams, s.mean_points_per_scan, s.min_points_per_scan,
                s.max_points_per_scan);
  }
  std::printf("keypoints: %zu (%.1f observations each, %zu outliers)\n", s.num_keypoints,
              s.mean_observations, s.num_outlier_keypoints);
  std::printf("depth: %.2f to %.2f m\n", s.min_depth, s.max_depth);
  std::printf("pixels:");
  for (int l = 0; l < sim::kNumLabels; ++l) {
    std::printf(" %s %.1f%%%s", sim::ToString(static_cast<sim::Label>(l)),
                100 * s.label_fraction[l], l + 1 < sim::kNumLabels ? "," : "\n");
  }
  std::printf("textureless: %.1f%% of the pixels\n", 100 * s.textureless_fraction);
  std::printf("time: %.2f s generating, %.2f s writing\n", generate_seconds, write_seconds);
  return 0;
}

}  // namespace urbanmvs::cli
