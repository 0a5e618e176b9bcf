#include "urbanmvs/mvs/patch_match.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <optional>
#include <stdexcept>

#include "backend.h"
#include "frame_view_builder.h"
#include "ground_plane.h"
#include "planar_prior.h"
#include "schedule.h"
#include "urbanmvs/core/error.h"
#include "urbanmvs/core/log.h"
#include "urbanmvs/core/timer.h"
#include "urbanmvs/mvs/seed_fallback.h"
#include "urbanmvs/mvs/source_views.h"

namespace urbanmvs::mvs {
namespace {

using internal::LevelTask;
using internal::Stage;

constexpr float kDegToRad = 3.14159265358979f / 180.f;
// The seed fallback's multi-view check: fusion's and docs/PROTOCOL.md's mv-filter thresholds.
constexpr float kFallbackReprojection = 2.f;  // pixels
constexpr float kFallbackRelativeDepth = 0.01f;

ImageU8 BinaryMask(const ImageU8& mask) {
  ImageU8 out(mask.width(), mask.height(), 1);
  for (size_t i = 0; i < out.size(); ++i) out.data()[i] = mask.data()[i] != 0;
  return out;
}

// A coarse pixel is valid only if all four finer pixels are.
ImageU8 DownsampleMask(const ImageU8& mask) {
  ImageU8 out(mask.width() / 2, mask.height() / 2, 1);
  for (int y = 0; y < out.height(); ++y) {
    for (int x = 0; x < out.width(); ++x) {
      out(x, y) = mask(2 * x, 2 * y) && mask(2 * x + 1, 2 * y) && mask(2 * x, 2 * y + 1) &&
                  mask(2 * x + 1, 2 * y + 1);
    }
  }
  return out;
}

// Seeds at a level: per block of 2^level pixels, the seeded pixel nearest the block's centre.
// `depth` and `normal` (3 per pixel) for the initialization; `planes` (depth 0 = none) for the seed
// prior.
void SeedsAtLevel(const SeedMap& seeds, int level, int width, int height, std::vector<float>* depth,
                  std::vector<float>* normal, std::vector<impl::Plane>* planes) {
  depth->assign(static_cast<size_t>(width) * height, 0.f);
  normal->assign(static_cast<size_t>(width) * height * 3, 0.f);
  planes->assign(static_cast<size_t>(width) * height, impl::Plane{0.f, 0.f, -1.f, 0.f});
  const int f = 1 << level;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      float best = 1e30f;
      int bx = -1, by = -1;
      const float cx = x * f + 0.5f * (f - 1), cy = y * f + 0.5f * (f - 1);
      for (int v = y * f; v < (y + 1) * f && v < seeds.depth.height(); ++v) {
        for (int u = x * f; u < (x + 1) * f && u < seeds.depth.width(); ++u) {
          if (!seeds.valid(u, v) || !(seeds.depth(u, v) > 0.f)) continue;
          const float d2 = (u - cx) * (u - cx) + (v - cy) * (v - cy);
          if (d2 < best) {
            best = d2;
            bx = u;
            by = v;
          }
        }
      }
      if (bx < 0) continue;
      const size_t i = static_cast<size_t>(y) * width + x;
      (*depth)[i] = seeds.depth(bx, by);
      for (int c = 0; c < 3; ++c) (*normal)[3 * i + c] = seeds.normal(bx, by, c);
      hd::Vec3f n{seeds.normal(bx, by, 0), seeds.normal(bx, by, 1), seeds.normal(bx, by, 2)};
      if (!(hd::Dot(n, n) > 0.5f)) n = {0.f, 0.f, -1.f};
      (*planes)[i] = impl::MakePlane(hd::Normalized(n), seeds.depth(bx, by));
    }
  }
}

// A frame's camera at every pyramid level, after checking its camera and pose. `what` names the
// camera in the messages ("" for the reference camera, "right " for the stereo partner), `source`
// the dataset ("" if none).
std::vector<PinholeCamera> CameraLevels(const Frame& f, int num_scales, const char* what,
                                        const std::string& source) {
  const std::string name = source.empty() ? f.name : StrCat(source, ": frame ", f.name);
  std::string error;
  if (!f.camera.Check(&error)) throw InputError(name, StrCat("bad ", what, "camera: ", error));
  if (!IsValidPose(f.T_world_camera, 1e-4))
    throw InputError(name, StrCat(what, "pose is not a valid rigid transform"));
  const int min_size = 16 << (num_scales - 1);
  if (f.camera.width < min_size || f.camera.height < min_size) {
    throw InputError(name, StrCat(what, "image ", f.camera.width, "x", f.camera.height,
                                  " is too small for ", num_scales, " scales (at least ", min_size,
                                  "x", min_size, "; patch_match.num_scales)"));
  }
  std::vector<PinholeCamera> levels{f.camera};
  for (int l = 1; l < num_scales; ++l) levels.push_back(levels.back().Downsampled());
  return levels;
}

// A loaded frame's grey pyramid (finest first), after checking its image against its camera.
std::vector<ImageU8> GreyPyramid(const Frame& f, int num_scales, const char* what) {
  if (f.image.empty()) throw InputError(f.name, StrCat(what, "frame has no image"));
  if (f.image.width() != f.camera.width || f.image.height() != f.camera.height) {
    throw InputError(f.name, StrCat(what, "image is ", f.image.width(), "x", f.image.height(),
                                    " but the camera is ", f.camera.width, "x", f.camera.height));
  }
  std::vector<ImageU8> pyramid{ToGrey(f.image)};
  for (int l = 1; l < num_scales; ++l) pyramid.push_back(Downsample2x(pyramid.back()));
  return pyramid;
}

}  // namespace

struct PatchMatch::Impl {
  PatchMatchOptions options;
  std::unique_ptr<internal::Backend> backend;
  LevelRefiner* refiner = nullptr;
  Timeline* timeline = nullptr;
  PatchMatchStats stats;
  std::mutex stats_mutex;

  // Per-run state.
  const FrameSource* source = nullptr;
  std::vector<Frame> info;                          // cameras and poses of all frames
  std::vector<std::vector<PinholeCamera>> cameras;  // per frame, per level
  // The stereo partners (options.stereo_source and a source that has them): per frame, the
  // camera per level and the pose. A partner is stored in the backend under RightKey(frame).
  bool has_right = false;
  std::vector<std::vector<PinholeCamera>> right_cameras;
  std::vector<Pose> right_poses;
  internal::StagePlan plan;
  std::vector<hd::Vec3f> ground_normals;  // per frame (ground_height > 0)
  std::map<int, SeedMap> seeds;           // frames loaded but not yet initialized
  // Frames loaded but not yet downloaded whose seeds have a fallback (seed_fallback_cost > 0): the
  // seed planes and the fallback at full resolution.
  std::map<int, SeedMap> fallbacks;
  std::map<int, DepthNormalMaps> results;  // finished, waiting to be retired
  std::mutex state_mutex;

  void AddTime(double PatchMatchStats::*field, double seconds) {
    std::lock_guard<std::mutex> lock(stats_mutex);
    stats.*field += seconds;
  }

  // One step of a stage: its time goes to a field of the statistics and, as a span, to the
  // timeline.
  class StepClock {
   public:
    StepClock(Impl& m, double PatchMatchStats::*field, const char* name, int frame, int level)
        : m_(m), field_(field), span_(m.timeline, name, frame, level) {}
    ~StepClock() { m_.AddTime(field_, timer_.Seconds()); }

   private:
    Impl& m_;
    double PatchMatchStats::*field_;
    Timer timer_;
    Timeline::Span span_;
  };

  int RightKey(int frame) const { return static_cast<int>(info.size()) + frame; }

  LevelTask MakeTask(int frame, int level, int worker) const {
    LevelTask t;
    t.frame = frame;
    t.level = level;
    t.worker = worker;
    t.K = internal::ToIntrinsics(cameras[frame][level]);
    for (int s : plan.sources[frame]) {
      internal::SourceLink link;
      link.frame = s;
      link.K = internal::ToIntrinsics(cameras[s][level]);
      link.T_src_ref =
          internal::ToRigid(info[s].T_world_camera.inverse() * info[frame].T_world_camera);
      t.sources.push_back(link);
    }
    if (has_right) {
      if (t.sources.size() >= static_cast<size_t>(impl::kMaxSources)) t.sources.pop_back();
      internal::SourceLink link;
      link.frame = RightKey(frame);
      link.K = internal::ToIntrinsics(right_cameras[frame][level]);
      link.T_src_ref = internal::ToRigid(right_poses[frame].inverse() * info[frame].T_world_camera);
      t.sources.push_back(link);
    }
    t.min_depth = static_cast<float>(options.min_depth);
    t.max_depth = static_cast<float>(options.max_depth);
    if (options.ground_height > 0.0) {
      t.ground_normal = ground_normals[frame];
      t.ground_height = static_cast<float>(options.ground_height);
      if (options.ground_floor_tolerance > 0.0) {
        t.ground_floor = static_cast<float>(options.ground_height + options.ground_floor_tolerance);
      }
    }
    t.cost.sigma_spatial = options.sigma_spatial;
    t.cost.sigma_color = options.sigma_color;
    t.cost.good_threshold = options.good_threshold;
    t.cost.bad_threshold = options.bad_threshold;
    t.cost.num_view_samples = options.num_view_samples;
    const uint64_t seed = options.random_seed;
    t.key0 = static_cast<uint32_t>(seed) ^ (static_cast<uint32_t>(seed >> 32) * 0x9E3779B9u);
    // Keyed by the frame's own number, not its position in this run: a run over a sub-range (a
    // resumed reconstruction) draws the same numbers for the same frame.
    t.key1 = static_cast<uint32_t>(info[frame].index) * 8u + static_cast<uint32_t>(level);
    return t;
  }

  impl::PassParams BasePass() const {
    impl::PassParams p;
    p.perturbation = options.perturbation;
    p.sigma_depth = static_cast<float>((options.max_depth - options.min_depth) / 64.0);
    p.sigma_angle = options.prior_sigma_angle_deg * kDegToRad;
    p.lambda_rep = options.lambda_rep;
    p.tau = options.tau;
    p.lambda_cons = options.lambda_cons;
    p.seed_sigma = options.seed_prior_sigma;
    p.seed_weight = options.seed_prior_weight;
    return p;
  }

  void BuildPlan() {
    plan = internal::StagePlan();
    plan.stages.push_back({Stage::kLoad, 0, 0, false, false});
    for (int level = options.num_scales - 1; level >= 0; --level) {
      plan.stages.push_back(
          {Stage::kPhotometric, level, 0, options.num_geom_iterations == 0, false});
      for (int g = 1; g <= options.num_geom_iterations; ++g) {
        plan.stages.push_back(
            {Stage::kGeometric, level, g, g == options.num_geom_iterations, false});
      }
    }
    for (size_t i = 0; i + 1 < plan.stages.size(); ++i) {
      plan.stages[i].publish = plan.stages[i + 1].kind == Stage::kGeometric;
    }
    std::vector<Pose> poses;
    for (const Frame& f : info) poses.push_back(f.T_world_camera);
    const auto selection = SelectSourceViews(poses, options);
    ground_normals = internal::GroundNormals(poses, options.min_baseline);
    const int n = static_cast<int>(info.size());
    plan.sources.assign(n, {});
    plan.skipped.assign(n, false);
    for (int i = 0; i < n; ++i) {
      plan.sources[i] = selection[i].sources;
      if (!selection[i].skipped_stopped.empty()) {
        std::string skipped;
        for (int j : selection[i].skipped_stopped) skipped += " " + std::to_string(info[j].index);
        LogWarning(StrCat("frame ", info[i].index, ": skipped source frame(s)", skipped,
                          ": baseline below ", options.min_baseline, " m (vehicle stopped?)"));
      }
      if (plan.sources[i].empty()) {
        plan.skipped[i] = true;
        LogWarning(StrCat("frame ", info[i].index,
                          ": no source view with a usable baseline; not reconstructed"));
      }
    }
  }

  void RunStage(int frame, int stage_index, int worker, const SeedFunction& seed_fn) {
    Timer stage_timer;
    RunStageImpl(frame, stage_index, worker, seed_fn);
    std::lock_guard<std::mutex> lock(stats_mutex);
    stats.frame_seconds[frame] += stage_timer.Seconds();
  }

  void RunStageImpl(int frame, int stage_index, int worker, const SeedFunction& seed_fn) {
    const Stage& stage = plan.stages[stage_index];
    if (stage.kind == Stage::kLoad) {
      const StepClock clock(*this, &PatchMatchStats::load, "load", frame, -1);
      Load(frame, seed_fn);
      return;
    }
    const LevelTask task = MakeTask(frame, stage.level, worker);
    const int coarsest = options.num_scales - 1;
    impl::PassParams pass = BasePass();
    if (stage.kind == Stage::kPhotometric) {
      std::optional<StepClock> clock;
      clock.emplace(*this, &PatchMatchStats::initialize, "initialize", frame, stage.level);
      std::vector<float> depth, normal;
      std::vector<impl::Plane> seed_planes;
      {
        std::lock_guard<std::mutex> lock(state_mutex);
        const auto it = seeds.find(frame);
        if (it != seeds.end() && !it->second.empty()) {
          SeedsAtLevel(it->second, stage.level, task.K.width, task.K.height, &depth, &normal,
                       &seed_planes);
        }
        if (it != seeds.end() && (stage.level == 0 || options.seed_prior_sigma <= 0.f))
          seeds.erase(it);
      }
      if (stage.level == coarsest) {
        impl::SeedView sv;
        sv.depth = depth.empty() ? nullptr : depth.data();
        sv.normal = normal.empty() ? nullptr : normal.data();
        sv.depth_sigma = options.seed_depth_noise;
        sv.angle_sigma = options.seed_normal_noise_deg * kDegToRad;
        backend->Initialize(task, sv, 1);
      } else {
        impl::UpsampleParams up;
        up.Kc = internal::ToIntrinsics(cameras[frame][stage.level + 1]);
        up.sigma_spatial = options.upsample_sigma_spatial;
        up.sigma_range = options.upsample_sigma_range;
        up.radius = options.upsample_radius;
        backend->Upsample(task, up);
      }
      if (!seed_planes.empty() && options.seed_prior_sigma > 0.f) {
        // The seed prior of this level; at finer levels unreliable pixels restart from their seed.
        backend->SetSeeds(
            task, seed_planes,
            stage.level == coarsest ? impl::kMaxCost + 1.f : options.support_cost_threshold);
      }
      backend->Synchronize(task);

      clock.emplace(*this, &PatchMatchStats::photometric, "photometric", frame, stage.level);
      pass.iteration = 0;
      backend->Iterate(task, pass, options.num_photo_iterations, -1);
      if (stage.level != coarsest) backend->RestoreDetails(task, options.detail_margin);
      backend->Synchronize(task);
      clock.reset();

      if (options.num_planar_iterations > 0) {
        const StepClock planar(*this, &PatchMatchStats::planar, "planar", frame, stage.level);
        const auto support =
            backend->SupportPoints(task, options.support_cell_size, options.support_cost_threshold);
        const auto priors =
            internal::RasterizePlanarPriors(support, task.K, task.min_depth, task.max_depth);
        backend->SetPriors(task, priors, options.support_cost_threshold);
        pass.iteration = options.num_photo_iterations;
        pass.planar = true;
        backend->Iterate(task, pass, options.num_planar_iterations, -1);
        backend->ClearPriors(task);
        backend->Synchronize(task);
      }
    } else {
      const StepClock clock(*this, &PatchMatchStats::geometric, "geometric", frame, stage.level);
      pass.iteration = options.num_photo_iterations + options.num_planar_iterations +
                       (stage.geom_index - 1) * options.geom_pass_iterations;
      pass.geometric = true;
      pass.consistency = options.depth_normal_consistency;
      backend->Iterate(task, pass, options.geom_pass_iterations, stage_index - 1);
      backend->Synchronize(task);
    }

    if (stage.ends_level && options.refine && refiner != nullptr) {
      const StepClock clock(*this, &PatchMatchStats::refine, "refine", frame, stage.level);
      backend->Refine(task, *refiner);
      backend->Synchronize(task);
    }
    if (stage.publish) {
      backend->Publish(task, stage_index);
      backend->Synchronize(task);
    }
    if (stage_index + 1 == static_cast<int>(plan.stages.size())) {
      const StepClock clock(*this, &PatchMatchStats::output, "output", frame, stage.level);
      DepthNormalMaps maps = backend->Download(task);
      SeedMap fallback;
      {
        std::lock_guard<std::mutex> lock(state_mutex);
        const auto it = fallbacks.find(frame);
        if (it != fallbacks.end()) {
          fallback = std::move(it->second);
          fallbacks.erase(it);
        }
      }
      if (!fallback.empty()) {
        // Fusion's check against the sources' depth of the last geometric pass.
        ImageU8 views;
        if (stage.kind == Stage::kGeometric && options.seed_fallback_views > 0) {
          views = backend->ConsistentViews(task, stage_index - 1, kFallbackReprojection,
                                           kFallbackRelativeDepth);
        }
        ApplySeedFallback(fallback, {options.seed_fallback_cost, options.seed_fallback_views},
                          &maps, views.empty() ? nullptr : &views);
      }
      std::lock_guard<std::mutex> lock(state_mutex);
      results[frame] = std::move(maps);
    }
  }

  void Load(int frame, const SeedFunction& seed_fn) {
    Frame f = source->Load(frame);
    std::vector<ImageU8> pyramid = GreyPyramid(f, options.num_scales, "");
    std::vector<ImageU8> masks;
    if (f.HasMask()) {
      if (!f.mask.SameShape(f.image))
        throw InputError(f.name, "mask size differs from the image size");
      masks.push_back(BinaryMask(f.mask));
      for (int l = 1; l < options.num_scales; ++l) masks.push_back(DownsampleMask(masks.back()));
    }
    if (has_right) {
      backend->AddFrame(RightKey(frame),
                        GreyPyramid(source->LoadRight(frame), options.num_scales, "right "), {});
    }
    SeedMap s;
    if (seed_fn) {
      const Timeline::Span span(timeline, "seeds", frame);
      s = seed_fn(frame, f);
    }
    if (!s.empty() && !s.depth.SameShape(f.image)) {
      throw std::invalid_argument(StrCat("frame ", f.index, ": seed map is ", s.depth.width(), "x",
                                         s.depth.height(), ", image is ", f.image.width(), "x",
                                         f.image.height()));
    }
    {
      std::lock_guard<std::mutex> lock(state_mutex);
      if (options.seed_fallback_cost > 0.f && !s.fallback.empty()) {
        SeedMap& keep = fallbacks[frame];
        keep.depth = s.depth;
        keep.normal = s.normal;
        keep.valid = s.valid;
        keep.fallback = std::move(s.fallback);
      }
      seeds[frame] = std::move(s);
    }
    backend->AddFrame(frame, std::move(pyramid), std::move(masks));
  }
};

PatchMatch::PatchMatch(const PatchMatchOptions& options) : impl_(std::make_unique<Impl>()) {
  std::string error;
  if (!options.Check(&error)) throw std::invalid_argument("PatchMatchOptions: " + error);
  impl_->options = options;
  impl_->backend = options.backend == Backend::kCuda ? internal::CreateCudaBackend(options)
                                                     : internal::CreateCpuBackend(options);
}

PatchMatch::~PatchMatch() = default;

void PatchMatch::SetRefiner(LevelRefiner* refiner) { impl_->refiner = refiner; }
void PatchMatch::SetTimeline(Timeline* timeline) { impl_->timeline = timeline; }
const PatchMatchStats& PatchMatch::stats() const { return impl_->stats; }
const PatchMatchOptions& PatchMatch::options() const { return impl_->options; }

void PatchMatch::Run(const FrameSource& frames, const ResultCallback& on_result,
                     const SeedFunction& seed_fn) {
  Impl& m = *impl_;
  Timer total;
  m.stats = PatchMatchStats();
  m.source = &frames;
  m.info.clear();
  m.cameras.clear();
  m.seeds.clear();
  m.fallbacks.clear();
  m.results.clear();
  const int n = frames.size();
  for (int i = 0; i < n; ++i) {
    Frame f = frames.Info(i);
    m.cameras.push_back(CameraLevels(f, m.options.num_scales, "", frames.Source()));
    m.info.push_back(std::move(f));
  }
  m.has_right = m.options.stereo_source && frames.HasRight();
  m.right_cameras.clear();
  m.right_poses.clear();
  for (int i = 0; m.has_right && i < n; ++i) {
    const Frame r = frames.RightInfo(i);
    m.right_cameras.push_back(CameraLevels(r, m.options.num_scales, "right ", frames.Source()));
    m.right_poses.push_back(r.T_world_camera);
  }
  m.BuildPlan();
  m.stats.frame_seconds.assign(n, 0.0);

  const int workers = m.options.backend == Backend::kCuda ? m.options.gpu_streams : 1;
  internal::StageScheduler::Callbacks cb;
  cb.run = [&](int frame, int stage, int worker) { m.RunStage(frame, stage, worker, seed_fn); };
  cb.unpublish = [&](int frame, int stage) { m.backend->Unpublish(frame, stage); };
  cb.retire = [&](int frame) {
    const Timeline::Span span(m.timeline, "retire", frame);
    DepthNormalMaps maps;
    {
      std::lock_guard<std::mutex> lock(m.state_mutex);
      const auto it = m.results.find(frame);
      if (it != m.results.end()) {
        maps = std::move(it->second);
        m.results.erase(it);
      }
    }
    m.backend->RemoveFrame(frame);
    if (m.has_right) m.backend->RemoveFrame(m.RightKey(frame));
    if (m.plan.skipped[frame]) {
      ++m.stats.skipped_frames;
    } else {
      ++m.stats.frames;
    }
    if (on_result) on_result(frame, std::move(maps));
  };
  internal::StageScheduler scheduler(m.plan, workers, cb);
  scheduler.Run();
  m.stats.total = total.Seconds();
}

std::vector<DepthNormalMaps> PatchMatch::Run(const Sequence& sequence, const SeedFunction& seeds) {
  std::vector<DepthNormalMaps> out(sequence.frames.size());
  SequenceFrameSource source(sequence);
  Run(
      source, [&](int frame, DepthNormalMaps&& maps) { out[frame] = std::move(maps); }, seeds);
  return out;
}

}  // namespace urbanmvs::mvs
