// PatchMatch on a KITTI recording (odometry 04 unless --sequence names another folder under --data,
// odometry or raw) under the protocol of docs/PROTOCOL.md: the full schedule (or any
// configured subset) over a range of frames, timed per stage, scored against the frames' own LiDAR
// (dense and mv-filtered). Prints a table and writes JSON.
//
//   patch_match_benchmark [--data DIR] [--frames A:B] [--backend cpu|cuda] [--downscale N]
//                         [--config FILE] [--scales N] [--planar N] [--geom N] [--no-gc] [--json
//                         OUT] [--timeline TRACE.json]
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

#include "args.h"
#include "benchmark_main.h"
#include "urbanmvs/core/error.h"
#include "urbanmvs/core/log.h"
#include "urbanmvs/eval/depth_preview.h"
#include "urbanmvs/eval/lidar_ground_truth.h"
#include "urbanmvs/eval/metrics_report.h"
#include "urbanmvs/eval/moving_objects.h"
#include "urbanmvs/eval/sequence_evaluation.h"
#include "urbanmvs/gpu/device.h"
#include "urbanmvs/io/config.h"
#include "urbanmvs/io/dataset.h"
#include "urbanmvs/io/image_io.h"
#include "urbanmvs/mvs/patch_match.h"
#include "urbanmvs/mvs/source_views.h"
#include "urbanmvs/refine/graph_refiner.h"

namespace fs = std::filesystem;
using namespace urbanmvs;

namespace {

std::string DefaultDataRoot() {
  if (const char* env = std::getenv("URBANMVS_DATA")) return env;
  return "../shared/data";
}

double Median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

void Downscale(Sequence* seq, int times) {
  for (int t = 0; t < times; ++t) {
    for (Frame& f : seq->frames) {
      f.image = Downsample2x(f.image);
      f.camera = f.camera.Downsampled();
      if (f.HasMask()) f.mask = Downsample2x(f.mask);
    }
    for (Frame& f : seq->right_frames) {
      f.image = Downsample2x(f.image);
      f.camera = f.camera.Downsampled();
    }
  }
}

std::string MetricsJson(const eval::MetricsAccumulator& m) {
  eval::EvalReportInfo info;
  return eval::MetricsToJson(m, info);
}

int Run(int argc, char** argv) {
  cli::Args args(argc, argv,
                 {"data", "frames", "backend", "downscale", "config", "scales", "planar", "geom",
                  "json", "streams", "sequence", "preview", "set", "timeline"},
                 {"no-gc", "quiet", "refine"});
  if (args.Help()) {
    std::cout
        << "usage: patch_match_benchmark [--data DIR] [--sequence kitti_odometry_04] [--frames "
           "A:B]\n"
           "  [--backend cpu|cuda] [--downscale 0|1|2] [--config FILE] [--scales N] [--planar N]\n"
           "  [--geom N] [--no-gc] [--refine] [--streams N] [--set key=value,...] [--preview DIR]\n"
           "  [--json OUT] [--timeline TRACE.json]\n";
    return 0;
  }
  if (args.Has("quiet")) SetLogLevel(LogLevel::kWarning);
  const std::string dir =
      (fs::path(args.Get("data", DefaultDataRoot())) / args.Get("sequence", "kitti_odometry_04"))
          .string();
  io::DatasetOptions dataset;
  if (args.Has("config")) io::Config::Load(args.Get("config")).Read("dataset", &dataset);
  const auto range = args.GetRange("frames", {0, -1});
  dataset.first_frame = range.first;
  dataset.last_frame = range.second;
  dataset.grey = true;
  dataset.load_scans = true;
  // The stereo partner where the recording has one (patch_match.stereo_source).
  dataset.load_right = io::HasRightCamera(dir, dataset);
  Sequence seq = io::ReadDataset(dir, dataset);
  const int downscale = args.GetInt("downscale", 0);
  Downscale(&seq, downscale);

  mvs::PatchMatchOptions options;
  if (args.Has("config")) {
    const io::Config config = io::Config::Load(args.Get("config"));
    config.Read("patch_match", &options);
  }
  if (args.Has("set")) {
    // --set "key=value,key=value": patch_match keys, for parameter sweeps.
    std::string yaml = "patch_match:\n";
    std::stringstream items(args.Get("set"));
    for (std::string item; std::getline(items, item, ',');) {
      const size_t eq = item.find('=');
      if (eq == std::string::npos)
        throw cli::UsageError("--set: expected key=value, got '" + item + "'");
      yaml += "  " + item.substr(0, eq) + ": " + item.substr(eq + 1) + "\n";
    }
    const io::Config config = io::Config::FromString(yaml, "--set");
    config.Read("patch_match", &options);
    config.CheckNoUnusedKeys();
  }
  if (args.Has("backend") && !mvs::FromString(args.Get("backend"), &options.backend)) {
    throw cli::UsageError("--backend: expected cpu or cuda");
  }
  options.num_scales = args.GetInt("scales", options.num_scales);
  options.num_planar_iterations = args.GetInt("planar", options.num_planar_iterations);
  options.num_geom_iterations = args.GetInt("geom", options.num_geom_iterations);
  options.gpu_streams = args.GetInt("streams", options.gpu_streams);
  if (args.Has("no-gc")) options.depth_normal_consistency = false;

  const std::string device =
      options.backend == mvs::Backend::kCuda ? gpu::DeviceDescription(0) : "CPU";
  std::printf("PatchMatch benchmark: %s, %d frames of %dx%d%s, backend %s (%s)\n", dir.c_str(),
              seq.size(), seq.frames[0].camera.width, seq.frames[0].camera.height,
              seq.HasRight() && options.stereo_source ? " + stereo partner" : "",
              mvs::ToString(options.backend), device.c_str());
  std::printf(
      "schedule: %d scales, N_photo %d, N_planar %d, N_geom %d, GC %s, Ref %s, K %d, depth "
      "%.2f-%.1f m\n",
      options.num_scales, options.num_photo_iterations, options.num_planar_iterations,
      options.num_geom_iterations, options.depth_normal_consistency ? "on" : "off",
      args.Has("refine") ? "on" : "off", options.num_sources, options.min_depth, options.max_depth);

  // --refine: the global refiner after every level (the paper's Ref), with the config's refine:
  // section.
  refine::RefinerOptions refiner_options;
  if (args.Has("config")) io::Config::Load(args.Get("config")).Read("refine", &refiner_options);
  refiner_options.backend = options.backend;
  std::unique_ptr<refine::GraphRefiner> refiner;
  options.refine = args.Has("refine");
  mvs::PatchMatch pm(options);
  if (options.refine) {
    refiner = std::make_unique<refine::GraphRefiner>(refiner_options);
    pm.SetRefiner(refiner.get());
  }
  // --timeline: every stage of every frame per worker (a Chrome trace), and its summary below.
  Timeline timeline;
  if (args.Has("timeline")) pm.SetTimeline(&timeline);
  std::vector<DepthNormalMaps> maps = pm.Run(seq);
  if (args.Has("timeline")) {
    timeline.WriteChromeTrace(args.Get("timeline"));
    std::printf("%s", timeline.Summary().c_str());
  }
  const mvs::PatchMatchStats& st = pm.stats();

  // Quality: protocol of docs/PROTOCOL.md (sources: the 4 temporal neighbours).
  std::vector<Pose> poses;
  for (const Frame& f : seq.frames) poses.push_back(f.T_world_camera);
  mvs::PatchMatchOptions protocol = options;
  protocol.num_sources = 4;
  std::vector<std::vector<int>> sources;
  for (const auto& s : mvs::SelectSourceViews(poses, protocol)) sources.push_back(s.sources);
  std::vector<ImageF> depth;
  for (DepthNormalMaps& m : maps) depth.push_back(std::move(m.depth));
  const eval::SequenceEvaluation quality = eval::EvaluateSequence(seq, depth, sources);
  const eval::MetricsAccumulator& dense = quality.dense;
  const eval::MetricsAccumulator& filtered = quality.filtered;
  // The same scores on the ground truth's moving-object pixels and on the static ones apart.
  std::vector<ImageU8> static_masks, moving_masks;
  double breakdown[7][2] = {};  // static pixels: {sum of relative errors, pixels}
  size_t num_gt = 0, num_moving = 0;
  for (int i = 0; i < seq.size(); ++i) {
    eval::LidarDepthOptions gt_options;
    gt_options.occlusion_window = eval::ScaledOcclusionWindow(seq.frames[i].camera.fx);
    const ImageF gt = eval::GroundTruthFromLidar(seq.scans[i], seq.T_camera_lidar,
                                                 seq.frames[i].camera, gt_options);
    ImageU8 moving = eval::MovingObjectMask(seq, i, gt);
    ImageU8 still(moving.width(), moving.height(), 1, 0);
    for (size_t k = 0; k < moving.size(); ++k) {
      still.data()[k] = !moving.data()[k];
      num_gt += gt.data()[k] > 0.f;
      num_moving += moving.data()[k];
    }
    // Where the error is: pixel-weighted AbsRel by ground-truth depth and by image row (thirds).
    for (int y = 0; y < gt.height(); ++y) {
      for (int x = 0; x < gt.width(); ++x) {
        const float g = gt(x, y), p = depth[i](x, y);
        if (!(g > 0.f) || !(p > 0.f) || moving(x, y)) continue;
        const int bin = g < 10.f ? 0 : g < 20.f ? 1 : g < 40.f ? 2 : 3;
        const int third = std::min(2, 3 * y / gt.height());
        const double rel = std::abs(p - g) / g;
        breakdown[bin][0] += rel;
        breakdown[bin][1] += 1;
        breakdown[4 + third][0] += rel;
        breakdown[4 + third][1] += 1;
      }
    }
    if (args.Has("preview")) {
      // The error at the ground-truth pixels over the grey image: red = relative error (1 = 100 %
      // and more), blue = moving-object pixels.
      const ImageU8 grey = ToGrey(seq.frames[i].image);
      ImageU8 err(gt.width(), gt.height(), 3, 0);
      for (int y = 0; y < gt.height(); ++y) {
        for (int x = 0; x < gt.width(); ++x) {
          for (int c = 0; c < 3; ++c) err(x, y, c) = grey(x, y) / 3;
          const float g = gt(x, y), p = depth[i](x, y);
          if (!(g > 0.f)) continue;
          const double rel = p > 0.f ? std::min(1.0, std::abs(double(p) - g) / g) : 1.0;
          err(x, y, 0) = static_cast<uint8_t>(55 + 200 * rel);
          err(x, y, 1) = static_cast<uint8_t>(55 * (1 - rel));
          err(x, y, 2) = moving(x, y) ? 255 : 0;
        }
      }
      const fs::path preview = args.Get("preview");
      fs::create_directories(preview);
      io::WritePng(
          (preview / (fs::path(seq.frames[i].name).stem().string() + "_error.png")).string(), err);
    }
    static_masks.push_back(std::move(still));
    moving_masks.push_back(std::move(moving));
  }
  const eval::MetricsAccumulator on_static =
      eval::EvaluateSequence(seq, depth, sources, {}, static_masks).dense;
  const eval::MetricsAccumulator on_moving =
      eval::EvaluateSequence(seq, depth, sources, {}, moving_masks).dense;
  if (args.Has("preview")) {
    const fs::path p = args.Get("preview");
    fs::create_directories(p);
    for (int i = 0; i < seq.size(); ++i) {
      const std::string stem = fs::path(seq.frames[i].name).stem().string();
      eval::WriteDepthPreview((p / (stem + "_depth.png")).string(), depth[i], 1.0, 60.0);
    }
  }

  const double n = std::max(1, st.frames);
  std::printf("\n%-14s %10s\n", "stage", "ms/frame");
  const std::pair<const char*, double> stages[] = {
      {"load", st.load},     {"initialize", st.initialize}, {"photometric", st.photometric},
      {"planar", st.planar}, {"geometric", st.geometric},   {"refine", st.refine},
      {"output", st.output}};
  for (const auto& [name, seconds] : stages) std::printf("%-14s %10.2f\n", name, 1e3 * seconds / n);
  const double wall_ms = 1e3 * st.total / n;
  const double median_ms = 1e3 * Median(st.frame_seconds);
  std::printf("%-14s %10.2f   (wall clock of the run / frames)\n", "per frame", wall_ms);
  std::printf("%-14s %10.2f   (median over frames of the frame's own stage times)\n",
              "frame median", median_ms);
  std::printf("\nquality (protocol of docs/PROTOCOL.md, %d frames)\n%s\n", seq.size(), "dense:");
  std::printf("%s", eval::FormatMetricsTable(dense).c_str());
  std::printf("mv-filtered (>= 2 of 4 sources, reprojection < 2 px, relative depth < 0.01):\n%s",
              eval::FormatMetricsTable(filtered).c_str());
  std::printf("dense on static pixels:\n%s", eval::FormatMetricsTable(on_static).c_str());
  std::printf("dense on moving-object pixels (%.2f %% of the ground truth, %d frames):\n%s",
              num_gt ? 100.0 * num_moving / num_gt : 0.0, on_moving.NumScoredFrames(),
              eval::FormatMetricsTable(on_moving).c_str());
  std::printf("static pixels, AbsRel by ground-truth depth (share of pixels):");
  const char* bins[7] = {"< 10 m",    "10-20 m",      "20-40 m",     ">= 40 m",
                         "top third", "middle third", "bottom third"};
  const double num_static = breakdown[0][1] + breakdown[1][1] + breakdown[2][1] + breakdown[3][1];
  for (int b = 0; b < 7; ++b) {
    if (b == 4) std::printf("\n  by image row:");
    std::printf("  %s %.3f (%.0f %%)", bins[b],
                breakdown[b][1] ? breakdown[b][0] / breakdown[b][1] : 0.0,
                num_static ? 100.0 * breakdown[b][1] / num_static : 0.0);
  }
  std::printf("\n");
  // The first frame apart: all its sources lie on one side of it.
  const eval::DepthMetrics first = dense.frames().front().metrics;
  std::printf("first frame (%s), dense: AbsRel %.4f, RMSE %.3f m\n",
              dense.frames().front().name.c_str(), first.abs_rel, first.rmse);

  if (args.Has("json")) {
    std::ofstream out(args.Get("json"));
    out << "{\n  \"benchmark\": \"patch_match\",\n  \"dataset\": \"" << dir
        << "\",\n  \"device\": \"" << device << "\",\n  \"backend\": \""
        << mvs::ToString(options.backend) << "\",\n  \"frames\": " << seq.size()
        << ",\n  \"width\": " << seq.frames[0].camera.width
        << ",\n  \"height\": " << seq.frames[0].camera.height
        << ",\n  \"num_scales\": " << options.num_scales
        << ",\n  \"num_planar_iterations\": " << options.num_planar_iterations
        << ",\n  \"num_geom_iterations\": " << options.num_geom_iterations
        << ",\n  \"depth_normal_consistency\": "
        << (options.depth_normal_consistency ? "true" : "false")
        << ",\n  \"refine\": " << (options.refine ? "true" : "false")
        << ",\n  \"ms_per_frame\": " << wall_ms << ",\n  \"median_frame_ms\": " << median_ms
        << ",\n  \"stage_ms_per_frame\": {";
    bool first_stage = true;
    for (const auto& [name, seconds] : stages) {
      out << (first_stage ? "" : ", ") << "\"" << name << "\": " << 1e3 * seconds / n;
      first_stage = false;
    }
    out << "},\n  \"dense\": " << MetricsJson(dense)
        << ",\n  \"mv_filtered\": " << MetricsJson(filtered)
        << ",\n  \"dense_static\": " << MetricsJson(on_static)
        << ",\n  \"dense_moving\": " << MetricsJson(on_moving)
        << ",\n  \"moving_fraction\": " << (num_gt ? double(num_moving) / num_gt : 0.0)
        << ",\n  \"dense_frames\": [";
    for (size_t i = 0; i < dense.frames().size(); ++i) {
      const eval::DepthMetrics& m = dense.frames()[i].metrics;
      out << (i ? ", " : "") << "{\"name\": \"" << dense.frames()[i].name
          << "\", \"abs_rel\": " << m.abs_rel << ", \"rmse\": " << m.rmse << "}";
    }
    out << "]\n}\n";
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return urbanmvs::benchmarks::BenchmarkMain("patch_match_benchmark", Run, argc, argv);
}
