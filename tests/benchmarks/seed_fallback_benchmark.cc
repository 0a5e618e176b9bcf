// How a seeded run should keep its seeds: one seed-study run (PatchMatch with LiDAR seeds, the
// configured schedule and refiner, seed_fallback_cost forced to 0 so the maps are PatchMatch's own)
// scored as it is, as the seeds alone, as the provider's fallback alone, and with
// mvs::ApplySeedFallback at a grid of settings, some with the multi-view consistency of
// PatchMatch's depth (>= k of the 4 temporal neighbours agree, docs/PROTOCOL.md's mv-filter) as a
// further condition for a reliable pixel. Prints a table and writes JSON.
//
//   seed_fallback_benchmark DATASET [--config FILE] [--backend cpu|cuda] [--frames A:B]
//                           [--downscale N] [--seed-fraction F] [--count N|all] [--json OUT]
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "args.h"
#include "benchmark_main.h"
#include "urbanmvs/core/log.h"
#include "urbanmvs/eval/consistency_filter.h"
#include "urbanmvs/eval/depth_metrics.h"
#include "urbanmvs/eval/metrics_accumulator.h"
#include "urbanmvs/gpu/device.h"
#include "urbanmvs/io/config.h"
#include "urbanmvs/io/dataset.h"
#include "urbanmvs/mvs/seed_fallback.h"
#include "urbanmvs/refine/graph_refiner.h"
#include "urbanmvs/sensors/seed_provider.h"
#include "urbanmvs/studies/seed_study.h"

using namespace urbanmvs;

namespace {

struct Variant {
  std::string name;
  float max_cost = 0;       // 0 = PatchMatch as it is
  int min_consistent = 0;   // multi-view consistent sources PatchMatch's depth needs to count
  bool seeds_only = false;  // the seeds alone, no image
  bool fill_only = false;   // the provider's fallback alone (the planes, the gaps filled)
  eval::MetricsAccumulator all;
  double inside = 0, outside = 0;  // AbsRel sums over frames, inside / outside the seed planes
  int frames = 0;
};

struct KeptFrame {
  DepthNormalMaps maps;
  SeedMap seeds;
  ImageF seeds_only;
  ImageF gt;
  ImageU8 mask;
};

int Run(int argc, char** argv) {
  cli::Args args(
      argc, argv,
      {"config", "backend", "frames", "downscale", "seed-fraction", "count", "json", "provider"},
      {"quiet"});
  if (args.Help() || args.Positional().size() != 1) {
    std::cout << "usage: seed_fallback_benchmark DATASET [--config FILE] [--backend cpu|cuda]\n"
                 "  [--frames A:B] [--downscale N] [--seed-fraction F] [--count N|all]\n"
                 "  [--provider lidar] [--json OUT]\n";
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
  const std::string provider = args.Get("provider", "lidar");
  std::vector<studies::StudyProvider> providers;
  providers.push_back({provider, sensors::CreateSeedProvider(provider, config)});
  dataset.load_right = dataset.load_right || providers.back().provider->NeedsRightCamera();
  studies::SeedStudyOptions study;
  config.Read("patch_match", &study.patch_match);
  if (args.Has("backend") && !mvs::FromString(args.Get("backend"), &study.patch_match.backend))
    throw cli::UsageError("--backend: expected cpu or cuda");
  study.patch_match.seed_fallback_cost = 0.f;  // PatchMatch's own maps; the variants below apply it
  study.seed_fraction = args.GetDouble("seed-fraction", 0.05);
  const std::string count = args.Get("count", "all");
  study.counts = {count == "all" ? -1 : args.GetInt("count", -1)};
  refine::RefinerOptions refiner_options;
  config.Read("refine", &refiner_options);
  refiner_options.backend = study.patch_match.backend;
  std::unique_ptr<refine::GraphRefiner> refiner;
  if (study.patch_match.refine) {
    refiner = std::make_unique<refine::GraphRefiner>(refiner_options);
    study.refiner = refiner.get();
  }
  Sequence seq = io::ReadDataset(path, dataset);
  const int downscale = args.GetInt("downscale", 1);
  if (downscale > 1) seq = studies::DownsampleSequence(seq, downscale);

  std::map<int, KeptFrame> kept;
  study.on_frame = [&](const studies::SeedStudyFrame& f) {
    KeptFrame k;
    k.maps = *f.maps;
    if (f.seeds != nullptr) k.seeds = *f.seeds;
    if (f.seeds_only != nullptr) k.seeds_only = *f.seeds_only;
    k.gt = *f.ground_truth;
    k.mask = *f.eval_mask;
    kept[f.frame] = std::move(k);
  };
  const std::vector<studies::SeedStudyRun> runs = studies::RunSeedStudy(seq, providers, study);

  // Multi-view consistency of PatchMatch's own depth against the 4 temporal neighbours.
  std::map<int, ImageU8> consistent;
  for (auto& [i, k] : kept) {
    eval::DepthView ref{&k.maps.depth, seq.frames[i].camera, seq.frames[i].T_world_camera};
    std::vector<eval::DepthView> sources;
    for (int d : {-2, -1, 1, 2}) {
      const auto it = kept.find(i + d);
      if (it == kept.end()) continue;
      sources.push_back(
          {&it->second.maps.depth, seq.frames[i + d].camera, seq.frames[i + d].T_world_camera});
    }
    ImageU8 n;
    eval::FilterConsistentDepth(ref, sources, {}, &n);
    consistent[i] = std::move(n);
  }

  std::vector<Variant> variants;
  variants.emplace_back();
  variants.back().name = "patchmatch as it is";
  Variant alone;
  alone.name = "seeds alone";
  alone.seeds_only = true;
  variants.push_back(alone);
  Variant fill;
  fill.name = "the fallback alone";
  fill.fill_only = true;
  variants.push_back(fill);
  for (int k : {0, 1, 2, 3}) {
    // (cost < 2 accepts every pixel that some view sees: then the multi-view check decides.)
    for (float c : {0.1f, 0.2f, 0.3f, 0.4f, 0.6f, 2.0f}) {
      char name[96];
      std::snprintf(name, sizeof(name), "seed planes, else cost<%.1f mv>=%d", c, k);
      Variant v;
      v.name = name;
      v.max_cost = c;
      v.min_consistent = k;
      variants.push_back(v);
    }
  }
  const eval::EvalOptions metrics;
  for (auto& [i, k] : kept) {
    ImageU8 inside(k.mask.width(), k.mask.height(), 1, 0), outside = inside;
    const bool seeded = !k.seeds.empty();
    for (int y = 0; y < k.mask.height(); ++y) {
      for (int x = 0; x < k.mask.width(); ++x) {
        if (k.mask(x, y) == 0) continue;
        (seeded && k.seeds.valid(x, y) ? inside : outside)(x, y) = 255;
      }
    }
    for (Variant& v : variants) {
      DepthNormalMaps m;
      const ImageF* depth = &k.maps.depth;
      if (v.seeds_only) {
        depth = &k.seeds_only;
      } else if (v.fill_only) {
        depth = &k.seeds.fallback;
      } else if (v.max_cost > 0.f) {
        m = k.maps;
        mvs::ApplySeedFallback(k.seeds, {v.max_cost, v.min_consistent}, &m, &consistent[i]);
        depth = &m.depth;
      }
      if (depth->empty()) continue;
      v.all.Add(seq.frames[i].name, eval::ComputeDepthMetrics(*depth, k.gt, metrics, k.mask));
      if (seeded) {
        v.inside += eval::ComputeDepthMetrics(*depth, k.gt, metrics, inside).abs_rel;
        v.outside += eval::ComputeDepthMetrics(*depth, k.gt, metrics, outside).abs_rel;
        ++v.frames;
      }
    }
  }
  const std::string device = study.patch_match.backend == mvs::Backend::kCuda
                                 ? gpu::DeviceDescription(0)
                                 : std::string("CPU");
  std::printf(
      "seed fallback: %s, %d frames of %dx%d, %s seeds (fraction %.2f, count %s, %.0f per "
      "frame), %s\n",
      path.c_str(), seq.size(), seq.frames[0].camera.width, seq.frames[0].camera.height,
      provider.c_str(), study.seed_fraction, count.c_str(), runs.back().mean_samples,
      device.c_str());
  std::printf("%-40s %8s %8s %8s %8s %8s\n", "variant", "AbsRel", "RMSE", "compl", "inside",
              "outside");
  std::ofstream json;
  if (args.Has("json")) json.open(args.Get("json"));
  if (json)
    json << "{\"dataset\": \"" << path << "\", \"device\": \"" << device
         << "\", \"seed_fraction\": " << study.seed_fraction << ", \"variants\": [";
  bool first = true;
  for (const Variant& v : variants) {
    const eval::DepthMetrics m = v.all.Mean();
    const double in = v.frames ? v.inside / v.frames : 0, out = v.frames ? v.outside / v.frames : 0;
    std::printf("%-40s %8.4f %8.3f %8.3f %8.4f %8.4f\n", v.name.c_str(), m.abs_rel, m.rmse,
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
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return urbanmvs::benchmarks::BenchmarkMain("seed_fallback_benchmark", Run, argc, argv);
}
