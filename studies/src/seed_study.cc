#include "urbanmvs/studies/seed_study.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <mutex>
#include <stdexcept>

#include "urbanmvs/core/error.h"
#include "urbanmvs/core/log.h"
#include "urbanmvs/core/progress.h"
#include "urbanmvs/core/timer.h"
#include "urbanmvs/eval/lidar_ground_truth.h"
#include "urbanmvs/eval/metrics_accumulator.h"
#include "urbanmvs/eval/scan_split.h"
#include "urbanmvs/io/file_io.h"
#include "urbanmvs/mvs/patch_match.h"
#include "urbanmvs/sensors/lidar_provider.h"

namespace urbanmvs::studies {

bool SeedStudyOptions::Check(std::string* error) const {
  if (!patch_match.Check(error)) {
    if (error != nullptr) *error = "patch_match." + *error;
    return false;
  }
  if (counts.empty()) {
    if (error != nullptr) *error = "counts: must not be empty";
    return false;
  }
  for (int c : counts) {
    if (c < -1) {
      if (error != nullptr)
        *error = StrCat("counts: every count must be >= -1 (-1 = all), found ", c);
      return false;
    }
  }
  if (noise_percent.empty()) {
    if (error != nullptr) *error = "noise_percent: must not be empty";
    return false;
  }
  for (double n : noise_percent) {
    if (!(std::isfinite(n) && n >= 0)) {
      if (error != nullptr)
        *error = StrCat("noise_percent: every level must be finite and >= 0, found ", n);
      return false;
    }
  }
  if (unscored_edge_frames < 0) {
    if (error != nullptr)
      *error = StrCat("unscored_edge_frames: must be >= 0 (is ", unscored_edge_frames, ")");
    return false;
  }
  if (!(seed_fraction > 0 && seed_fraction < 1)) {
    if (error != nullptr)
      *error = StrCat("seed_fraction: must be in (0, 1) (is ", seed_fraction, ")");
    return false;
  }
  eval::LidarDepthOptions gt = ground_truth;
  if (gt.occlusion_window == 0) gt.occlusion_window = 7;  // auto: any odd window passes the check
  if (!gt.Check(error)) {
    if (error != nullptr) *error = "ground_truth." + *error;
    return false;
  }
  if (!metrics.Check(error)) {
    if (error != nullptr) *error = "metrics." + *error;
    return false;
  }
  return true;
}

namespace {

// Ground truth and evaluation mask of every frame, and the sequence the providers see (scans = seed
// points).
struct StudyData {
  Sequence seed_sequence;
  std::vector<ImageF> gt;
  std::vector<ImageU8> eval_mask;
};

StudyData SplitSequence(const Sequence& sequence, const SeedStudyOptions& options) {
  if (sequence.frames.empty()) throw InputError(sequence.source, "the sequence has no frames");
  if (sequence.scans.size() != sequence.frames.size() || !sequence.has_lidar_extrinsic) {
    throw InputError(sequence.source,
                     StrCat("the seed study scores against LiDAR: it needs one scan per frame "
                            "and the LiDAR extrinsic (",
                            sequence.scans.size(), " scans, ", sequence.size(), " frames)"));
  }
  StudyData d;
  d.seed_sequence = sequence;
  for (int i = 0; i < sequence.size(); ++i) {
    const Frame& f = sequence.frames[i];
    const eval::ScanSplit split =
        eval::SplitScan(sequence.scans[i], sequence.T_camera_lidar, f.camera, options.seed_fraction,
                        options.seed + f.index);
    d.seed_sequence.scans[i] = split.seed_points;
    d.eval_mask.push_back(split.eval_mask);
    eval::LidarDepthOptions gt = options.ground_truth;
    if (gt.occlusion_window == 0) gt.occlusion_window = eval::ScaledOcclusionWindow(f.camera.fx);
    d.gt.push_back(
        eval::GroundTruthFromLidar(sequence.scans[i], sequence.T_camera_lidar, f.camera, gt));
  }
  return d;
}

// The PatchMatch run with one provider setting and, for a seeded run, the run of its seeds alone.
std::vector<SeedStudyRun> RunOne(const StudyData& data, sensors::SeedProvider* provider,
                                 const std::string& name, int count, double noise,
                                 const SeedStudyOptions& options, int index, int total) {
  SeedStudyRun run;
  run.provider = name;
  run.requested_count = count;
  run.noise_percent = noise;
  Timer timer;
  const Sequence& seq = data.seed_sequence;
  std::mutex mutex;
  double samples = 0, seeded = 0;
  // Per frame, until its result is scored: its seeds, and the seeds alone (no image).
  std::map<int, std::pair<SeedMap, ImageF>> seed_maps;
  mvs::PatchMatch::SeedFunction seed_fn;
  if (provider != nullptr) {
    seed_fn = [&](int frame, const Frame&) {
      sensors::SeedResult r = provider->Compute(seq, frame);
      // Kept for scoring: the map as PatchMatch gets it, and the seeds alone (the image-free
      // baseline, whatever the provider's fallback makes of the image).
      std::pair<SeedMap, ImageF> kept{r.map, ImageF()};
      if (!kept.first.empty()) kept.second = provider->SeedOnlyDepth(r.samples, seq.frames[frame]);
      const double pixels =
          static_cast<double>(seq.frames[frame].camera.width) * seq.frames[frame].camera.height;
      std::lock_guard<std::mutex> lock(mutex);
      samples += static_cast<double>(r.samples.size());
      seeded += r.map.empty() ? 0.0 : static_cast<double>(r.map.NumSeeded()) / pixels;
      if (!kept.first.empty()) seed_maps[frame] = std::move(kept);
      return std::move(r.map);
    };
  }
  double sum_seeded = 0, sum_seed = 0, sum_unseeded = 0;
  int split_frames = 0;
  const std::string count_text = count < 0 ? "all" : std::to_string(count);
  Progress progress(
      StrCat("run ", index, "/", total, " ", name, " n=", count_text, " noise ", noise, "%"),
      seq.size());
  eval::MetricsAccumulator metrics, seeds_only;
  mvs::PatchMatch pm(options.patch_match);
  if (options.refiner != nullptr) pm.SetRefiner(options.refiner);
  SequenceFrameSource source(seq);
  pm.Run(
      source,
      [&](int frame, DepthNormalMaps&& maps) {
        progress.Advance();
        SeedMap seeds;
        ImageF alone;
        {
          std::lock_guard<std::mutex> lock(mutex);
          auto it = seed_maps.find(frame);
          if (it != seed_maps.end()) {
            seeds = std::move(it->second.first);
            alone = std::move(it->second.second);
            seed_maps.erase(it);
          }
        }
        const int margin = options.unscored_edge_frames;
        if (maps.empty() || frame < margin || frame >= seq.size() - margin) return;
        const ImageU8& mask = data.eval_mask[frame];
        const ImageF& gt = data.gt[frame];
        metrics.Add(seq.frames[frame].name,
                    eval::ComputeDepthMetrics(maps.depth, gt, options.metrics, mask));
        if (options.on_frame) {
          SeedStudyFrame f;
          f.provider = &name;
          f.requested_count = count;
          f.noise_percent = noise;
          f.frame = frame;
          f.maps = &maps;
          f.seeds = seeds.empty() ? nullptr : &seeds;
          f.seeds_only = alone.empty() ? nullptr : &alone;
          f.ground_truth = &gt;
          f.eval_mask = &mask;
          options.on_frame(f);
        }
        if (provider == nullptr) return;
        {
          // No seeds for this frame: the seeds alone say nothing (completeness 0 there).
          const ImageF none(mask.width(), mask.height(), 1, 0.f);
          seeds_only.Add(
              seq.frames[frame].name,
              eval::ComputeDepthMetrics(alone.empty() ? none : alone, gt, options.metrics, mask));
        }
        if (seeds.empty()) return;
        // The evaluation mask split by the seed map (0 = not scored).
        ImageU8 inside(mask.width(), mask.height(), 1, 0), outside = inside;
        for (int y = 0; y < mask.height(); ++y) {
          for (int x = 0; x < mask.width(); ++x) {
            if (mask(x, y) == 0) continue;
            (seeds.valid(x, y) != 0 ? inside : outside)(x, y) = 255;
          }
        }
        sum_seeded += eval::ComputeDepthMetrics(maps.depth, gt, options.metrics, inside).abs_rel;
        sum_seed += eval::ComputeDepthMetrics(seeds.depth, gt, options.metrics, inside).abs_rel;
        sum_unseeded += eval::ComputeDepthMetrics(maps.depth, gt, options.metrics, outside).abs_rel;
        ++split_frames;
      },
      seed_fn);
  progress.Finish();
  run.metrics = metrics.Mean();
  if (split_frames > 0) {
    run.abs_rel_seeded = sum_seeded / split_frames;
    run.seed_abs_rel = sum_seed / split_frames;
    run.abs_rel_unseeded = sum_unseeded / split_frames;
  }
  run.frames = metrics.NumScoredFrames();
  run.mean_samples = samples / seq.size();
  run.mean_seeded_fraction = seeded / seq.size();
  run.seconds = timer.Seconds();
  LogInfo(StrCat("run ", index, "/", total, " ", name, " n=", count_text, " noise ", noise,
                 "%: ", run.mean_samples, " seeds/frame, RMSE ", run.metrics.rmse, " m, Abs Rel ",
                 run.metrics.abs_rel, ", completeness ", run.metrics.completeness, " (",
                 run.seconds, " s)"));
  std::vector<SeedStudyRun> runs{run};
  if (provider != nullptr) {
    SeedStudyRun alone = run;
    alone.method = "seeds_only";
    alone.metrics = seeds_only.Mean();
    alone.frames = seeds_only.NumScoredFrames();
    alone.abs_rel_seeded = alone.abs_rel_unseeded = 0;
    alone.seconds = 0;
    LogInfo(StrCat("  the same seeds alone: RMSE ", alone.metrics.rmse, " m, Abs Rel ",
                   alone.metrics.abs_rel, ", completeness ", alone.metrics.completeness));
    runs.push_back(alone);
  }
  return runs;
}

}  // namespace

std::vector<SeedStudyRun> RunSeedStudy(const Sequence& sequence,
                                       std::vector<StudyProvider>& providers,
                                       const SeedStudyOptions& options,
                                       const std::function<void(const SeedStudyRun&)>& on_run) {
  if (std::string error; !options.Check(&error))
    throw std::invalid_argument("SeedStudyOptions: " + error);
  for (const StudyProvider& p : providers) {
    if (!p.provider) throw std::invalid_argument("RunSeedStudy: provider '" + p.name + "' is null");
  }
  if (2 * options.unscored_edge_frames >= sequence.size()) {
    throw std::invalid_argument(StrCat("RunSeedStudy: unscored_edge_frames ",
                                       options.unscored_edge_frames, " leaves none of the ",
                                       sequence.size(), " frames to score"));
  }
  // Fail before the scan split if the backend cannot run here (a CUDA run without a GPU).
  { mvs::PatchMatch probe(options.patch_match); }
  const StudyData data = SplitSequence(sequence, options);
  for (StudyProvider& p : providers) p.provider->Prepare(data.seed_sequence);

  bool baseline = false;
  int seeded_counts = 0;
  for (int c : options.counts) {
    baseline |= c == 0;
    seeded_counts += c != 0;
  }
  const int total =
      (baseline ? 1 : 0) +
      static_cast<int>(providers.size() * options.noise_percent.size()) * seeded_counts;
  std::vector<SeedStudyRun> runs;
  int index = 0;
  auto record = [&](std::vector<SeedStudyRun> done) {
    for (SeedStudyRun& run : done) {
      if (on_run) on_run(run);
      runs.push_back(std::move(run));
    }
  };
  if (baseline) record(RunOne(data, nullptr, "none", 0, 0.0, options, ++index, total));
  for (StudyProvider& p : providers) {
    const sensors::SeedQualityOptions base = p.provider->quality();
    for (double noise : options.noise_percent) {
      for (int count : options.counts) {
        if (count == 0) continue;
        sensors::SeedQualityOptions q = base;
        q.max_samples = count;
        q.depth_noise_percent = noise;
        q.seed = options.seed;
        p.provider->set_quality(q);
        record(RunOne(data, p.provider.get(), p.name, count, noise, options, ++index, total));
      }
    }
    p.provider->set_quality(base);
  }
  return runs;
}

Sequence DownsampleSequence(const Sequence& sequence, int factor) {
  if (factor != 1 && factor != 2 && factor != 4 && factor != 8) {
    throw std::invalid_argument(
        StrCat("DownsampleSequence: factor must be 1, 2, 4 or 8 (is ", factor, ")"));
  }
  Sequence out = sequence;
  auto shrink = [](Frame* f) {
    if (!f->image.empty()) f->image = Downsample2x(f->image);
    if (f->HasMask()) {
      ImageU8 m(f->mask.width() / 2, f->mask.height() / 2, 1, 0);
      for (int y = 0; y < m.height(); ++y) {
        for (int x = 0; x < m.width(); ++x) {
          const bool keep = f->mask(2 * x, 2 * y) && f->mask(2 * x + 1, 2 * y) &&
                            f->mask(2 * x, 2 * y + 1) && f->mask(2 * x + 1, 2 * y + 1);
          m(x, y) = keep ? 255 : 0;
        }
      }
      f->mask = std::move(m);
    }
    f->camera = f->camera.Downsampled();
  };
  for (int s = factor; s > 1; s /= 2) {
    for (Frame& f : out.frames) shrink(&f);
    for (Frame& f : out.right_frames) shrink(&f);
  }
  return out;
}

std::string SeedStudyCsv(const std::vector<SeedStudyRun>& runs) {
  std::string csv =
      "provider,method,requested_count,noise_percent,mean_samples,mean_seeded_fraction,abs_rel,"
      "sq_rel,"
      "rmse,rmse_log,"
      "delta1,delta2,delta3,completeness,num_gt,num_evaluated,frames,seconds,abs_rel_seeded,"
      "seed_abs_rel,abs_rel_unseeded\n";
  char line[640];
  for (const SeedStudyRun& r : runs) {
    const eval::DepthMetrics& m = r.metrics;
    std::snprintf(
        line, sizeof(line),
        "%s,%s,%d,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%zu,%zu,%d,%.3f,%.6g,"
        "%.6g,%.6g\n",
        r.provider.c_str(), r.method.c_str(), r.requested_count, r.noise_percent, r.mean_samples,
        r.mean_seeded_fraction, m.abs_rel, m.sq_rel, m.rmse, m.rmse_log, m.delta1, m.delta2,
        m.delta3, m.completeness, m.num_gt, m.num_evaluated, r.frames, r.seconds, r.abs_rel_seeded,
        r.seed_abs_rel, r.abs_rel_unseeded);
    csv += line;
  }
  return csv;
}

void WriteSeedStudyCsv(const std::string& path, const std::vector<SeedStudyRun>& runs) {
  io::WriteFileAtomically(path, SeedStudyCsv(runs));
}

void WriteSeedStudyConfig(const std::string& path, const std::string& yaml) {
  io::WriteFileAtomically(path, yaml);
}

}  // namespace urbanmvs::studies
