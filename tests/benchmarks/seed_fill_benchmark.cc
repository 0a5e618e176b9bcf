// How to fill the gaps between seed planes without PatchMatch: the seeds' linear interpolation in
// the image (the seed-only baseline) against sensors::EdgeAwareFill, which follows the image's
// edges, at a grid of settings. LiDAR seeds as in the seed study (the same split of every scan into
// seeds and held-out points, scored on the held-out points), or stereo seeds scored on the same
// points. Prints a table and writes JSON.
//
//   seed_fill_benchmark DATASET [--config FILE] [--frames A:B] [--downscale N] [--seed-fraction F]
//                       [--provider lidar|stereo] [--reaches DEG,..] [--sigmas S,..] [--json OUT]
//                       [--breakdown]
//
// --breakdown: where each variant's squared error comes from, over the held-out pixels of all
// frames pooled: inside or outside the seed planes, by ground-truth depth.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "args.h"
#include "benchmark_main.h"
#include "urbanmvs/core/log.h"
#include "urbanmvs/eval/depth_metrics.h"
#include "urbanmvs/eval/lidar_ground_truth.h"
#include "urbanmvs/eval/metrics_accumulator.h"
#include "urbanmvs/eval/scan_split.h"
#include "urbanmvs/io/config.h"
#include "urbanmvs/io/dataset.h"
#include "urbanmvs/sensors/edge_aware_fill.h"
#include "urbanmvs/sensors/seed_provider.h"
#include "urbanmvs/studies/seed_study.h"

using namespace urbanmvs;

namespace {

// Pooled errors of one region (inside/outside the seed planes) and ground-truth depth bin.
constexpr double kBinEdges[] = {0, 10, 20, 40, 1e9};
constexpr int kBins = 4;
struct Bin {
  double pixels = 0, sq = 0, abs_rel = 0, signed_rel = 0;
};

struct Variant {
  std::string name;
  bool planes = true;  // seed planes where valid, else the fill
  sensors::EdgeAwareFillOptions fill;
  eval::MetricsAccumulator all;
  double inside = 0, outside = 0;
  int frames = 0;
  Bin bins[2][kBins];  // [outside, inside][depth bin]
};

void AddBreakdown(const ImageF& depth, const ImageF& gt, const ImageU8& mask, const SeedMap& planes,
                  const eval::EvalOptions& o, Variant* v) {
  for (int y = 0; y < gt.height(); ++y) {
    for (int x = 0; x < gt.width(); ++x) {
      const float g = gt(x, y), d = depth(x, y);
      if (mask(x, y) == 0 || !(g > 0) || !(d > 0) || !std::isfinite(d)) continue;
      const double gc = std::clamp<double>(g, o.min_depth, o.max_depth);
      const double dc = std::clamp<double>(d, o.min_depth, o.max_depth);
      int b = 0;
      while (b + 1 < kBins && gc >= kBinEdges[b + 1]) ++b;
      Bin& bin = v->bins[planes.valid(x, y) != 0 ? 1 : 0][b];
      bin.pixels += 1;
      bin.sq += (dc - gc) * (dc - gc);
      bin.abs_rel += std::abs(dc - gc) / gc;
      bin.signed_rel += (dc - gc) / gc;
    }
  }
}

void PrintBreakdown(const Variant& v) {
  double pixels = 0, sq = 0;
  for (const auto& region : v.bins)
    for (const Bin& b : region) pixels += b.pixels, sq += b.sq;
  if (pixels == 0) return;
  std::printf("\n%s: pooled RMSE %.3f m over %.0f pixels\n", v.name.c_str(), std::sqrt(sq / pixels),
              pixels);
  std::printf("  %-8s %-9s %8s %9s %8s %8s %9s\n", "region", "depth m", "pixels", "sq err", "RMSE",
              "AbsRel", "bias rel");
  for (int r = 1; r >= 0; --r) {
    for (int b = 0; b < kBins; ++b) {
      const Bin& bin = v.bins[r][b];
      if (bin.pixels == 0) continue;
      std::printf("  %-8s %3.0f-%-5.0f %7.1f%% %8.1f%% %8.3f %8.4f %+9.4f\n",
                  r ? "inside" : "outside", kBinEdges[b], std::min(kBinEdges[b + 1], 999.0),
                  100 * bin.pixels / pixels, 100 * bin.sq / sq, std::sqrt(bin.sq / bin.pixels),
                  bin.abs_rel / bin.pixels, bin.signed_rel / bin.pixels);
    }
  }
}

int Run(int argc, char** argv) {
  cli::Args args(
      argc, argv,
      {"config", "frames", "downscale", "seed-fraction", "json", "reaches", "sigmas", "provider"},
      {"quiet", "breakdown"});
  if (args.Help() || args.Positional().size() != 1) {
    std::cout
        << "usage: seed_fill_benchmark DATASET [--config FILE] [--frames A:B] [--downscale N]\n"
           "  [--seed-fraction F] [--provider lidar|stereo] [--reaches a,b,..] [--sigmas a,b,..]\n"
           "  [--json OUT] [--breakdown]\n";
    return args.Help() ? 0 : 2;
  }
  if (args.Has("quiet")) SetLogLevel(LogLevel::kWarning);
  const std::string path = args.Positional()[0];
  const io::Config config =
      args.Has("config") ? io::Config::Load(args.Get("config")) : io::Config();
  io::DatasetOptions dataset;
  config.Read("dataset", &dataset);
  const auto range = args.GetRange("frames", {dataset.first_frame, dataset.last_frame});
  dataset.first_frame = range.first;
  dataset.last_frame = range.second;
  dataset.load_scans = true;
  const std::string provider_name = args.Get("provider", "lidar");
  auto provider = sensors::CreateSeedProvider(provider_name, config);
  dataset.load_right = dataset.load_right || provider->NeedsRightCamera();
  const double fraction = args.GetDouble("seed-fraction", 0.05);
  Sequence seq = io::ReadDataset(path, dataset);
  const int downscale = args.GetInt("downscale", 1);
  if (downscale > 1) seq = studies::DownsampleSequence(seq, downscale);

  std::vector<Variant> variants(2);
  variants[0].name = "seeds alone";
  variants[0].planes = false;
  variants[1].name = "seed map + seeds alone";
  auto list = [&](const char* key, std::vector<double> values) {
    if (!args.Has(key)) return values;
    values.clear();
    std::stringstream text(args.Get(key));
    for (std::string v; std::getline(text, v, ',');) values.push_back(std::stod(v));
    return values;
  };
  variants[1].fill.reach_deg = 0;
  for (double reach : list("reaches", {0.4, 0.8, 1.6})) {
    for (double sigma : list("sigmas", {4, 6, 8})) {
      Variant v;
      v.fill.reach_deg = reach;
      v.fill.sigma_color = sigma;
      v.name = StrCat("edge-aware reach ", reach, " sigma ", sigma);
      variants.push_back(v);
    }
  }

  Sequence seed_seq = seq;
  std::vector<ImageU8> masks;
  std::vector<ImageF> gts;
  for (int i = 0; i < seq.size(); ++i) {
    const Frame& f = seq.frames[i];
    const eval::ScanSplit split =
        eval::SplitScan(seq.scans[i], seq.T_camera_lidar, f.camera, fraction, 2026 + f.index);
    seed_seq.scans[i] = split.seed_points;
    masks.push_back(split.eval_mask);
    eval::LidarDepthOptions gt;
    gt.occlusion_window = eval::ScaledOcclusionWindow(f.camera.fx);
    gts.push_back(eval::GroundTruthFromLidar(seq.scans[i], seq.T_camera_lidar, f.camera, gt));
  }
  provider->Prepare(seed_seq);
  const eval::EvalOptions metrics;
  for (int i = 0; i < seq.size(); ++i) {
    const Frame& f = seq.frames[i];
    const sensors::SeedResult r = provider->Compute(seed_seq, i);
    if (r.map.empty()) continue;
    const ImageF linear = provider->SeedOnlyDepth(r.samples, f);
    const ImageU8& mask = masks[i];
    ImageU8 inside(mask.width(), mask.height(), 1, 0), outside = inside;
    for (int y = 0; y < mask.height(); ++y)
      for (int x = 0; x < mask.width(); ++x)
        if (mask(x, y) != 0) (r.map.valid(x, y) != 0 ? inside : outside)(x, y) = 255;
    for (Variant& v : variants) {
      const ImageF depth =
          v.planes ? sensors::EdgeAwareFill(r.map, r.samples, f.image, f.camera, linear, v.fill)
                   : linear;
      v.all.Add(f.name, eval::ComputeDepthMetrics(depth, gts[i], metrics, mask));
      v.inside += eval::ComputeDepthMetrics(depth, gts[i], metrics, inside).abs_rel;
      v.outside += eval::ComputeDepthMetrics(depth, gts[i], metrics, outside).abs_rel;
      if (args.Has("breakdown")) AddBreakdown(depth, gts[i], mask, r.map, metrics, &v);
      ++v.frames;
    }
    if (args.Has("quiet")) continue;
    std::fprintf(stderr, "\rframe %d/%d", i + 1, seq.size());
  }
  std::fprintf(stderr, "\n");
  std::printf("seed fill: %s, %d frames of %dx%d, %s seeds (LiDAR fraction %.2f)\n", path.c_str(),
              seq.size(), seq.frames[0].camera.width, seq.frames[0].camera.height,
              provider_name.c_str(), fraction);
  std::printf("%-36s %8s %8s %8s %8s %8s\n", "variant", "AbsRel", "RMSE", "compl", "inside",
              "outside");
  std::ofstream json;
  if (args.Has("json")) json.open(args.Get("json"));
  if (json)
    json << "{\"dataset\": \"" << path << "\", \"seed_fraction\": " << fraction
         << ", \"variants\": [";
  bool first = true;
  for (const Variant& v : variants) {
    const eval::DepthMetrics m = v.all.Mean();
    const double in = v.frames ? v.inside / v.frames : 0, out = v.frames ? v.outside / v.frames : 0;
    std::printf("%-36s %8.4f %8.3f %8.3f %8.4f %8.4f\n", v.name.c_str(), m.abs_rel, m.rmse,
                m.completeness, in, out);
    if (json) {
      json << (first ? "" : ",") << "\n  {\"name\": \"" << v.name
           << "\", \"abs_rel\": " << m.abs_rel << ", \"rmse\": " << m.rmse
           << ", \"completeness\": " << m.completeness << ", \"abs_rel_inside\": " << in
           << ", \"abs_rel_outside\": " << out << "}";
      first = false;
    }
  }
  if (json) json << "\n]}\n";
  if (args.Has("breakdown"))
    for (const Variant& v : variants) PrintBreakdown(v);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return urbanmvs::benchmarks::BenchmarkMain("seed_fill_benchmark", Run, argc, argv);
}
