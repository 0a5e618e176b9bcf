// The CPU backend: the reference the tests trust. Maps live in std::vectors; every primitive is a
// ParallelFor over image rows calling the shared per-pixel code of impl/.
#include <map>
#include <mutex>

#include "backend.h"
#include "frame_view_builder.h"
#include "urbanmvs/core/cpu_clones.h"
#include "urbanmvs/core/parallel.h"

namespace urbanmvs::mvs::internal {
namespace {

// The pixels of one colour in row y (the matching window's loops vectorize in the AVX2 copy).
UMVS_CPU_CLONES void UpdateRow(const impl::FrameView& view, const impl::PassParams& pass, int y) {
  impl::RefPatch patch;
  for (int x = (y + pass.color) & 1; x < view.K0.width; x += 2) {
    if (view.num_sources <= 4) {
      impl::UpdatePixel<4>(view, pass, x, y, patch);
    } else {
      impl::UpdatePixel<impl::kMaxSources>(view, pass, x, y, patch);
    }
  }
}

struct CpuLevel {
  std::vector<impl::Plane> planes;
  std::vector<float> costs;
  std::vector<uint32_t> views;
  std::vector<impl::Plane> priors;  // empty = no planar priors
  std::vector<impl::Plane> seeds;   // empty = no seeds
  std::vector<impl::Plane> upsampled;
  std::vector<float> upsampled_costs;
};

struct CpuFrame {
  std::vector<ImageU8> pyramid;
  std::vector<std::vector<float>> values;  // the pyramid as floats (the cost's vector gathers)
  std::vector<ImageU8> masks;
  std::map<int, CpuLevel> levels;
  std::map<int, std::vector<float>> published;  // stage -> depth of the level it was published at
};

class CpuBackend final : public Backend {
 public:
  explicit CpuBackend(const PatchMatchOptions& options) : num_threads_(options.num_threads) {}

  void AddFrame(int frame, std::vector<ImageU8> pyramid, std::vector<ImageU8> masks) override {
    std::vector<std::vector<float>> values(pyramid.size());
    for (size_t l = 0; l < pyramid.size(); ++l) {
      values[l].assign(pyramid[l].data(), pyramid[l].data() + pyramid[l].size());
    }
    std::lock_guard<std::mutex> lock(mutex_);
    CpuFrame& f = frames_[frame];
    f.pyramid = std::move(pyramid);
    f.values = std::move(values);
    f.masks = std::move(masks);
  }

  void RemoveFrame(int frame) override {
    std::lock_guard<std::mutex> lock(mutex_);
    frames_.erase(frame);
  }

  void Initialize(const LevelTask& task, const impl::SeedView& seeds, uint32_t step) override {
    CpuLevel& level = Allocate(task);
    const impl::FrameView view = View(task, level, -1);
    ForEachPixel(task, [&](int x, int y) { impl::InitializePixel(view, seeds, x, y, step); });
    InitializeCosts(task, view);
  }

  void Upsample(const LevelTask& task, const impl::UpsampleParams& params) override {
    CpuLevel& fine = Allocate(task);
    impl::UpsampleParams p = params;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      p.coarse = frames_.at(task.frame).levels.at(task.level + 1).planes.data();
    }
    const impl::FrameView view = View(task, fine, -1);
    ForEachPixel(task, [&](int x, int y) {
      fine.planes[y * task.K.width + x] = impl::UpsamplePixel(view, p, x, y);
    });
    InitializeCosts(task, view);
    fine.upsampled = fine.planes;
    fine.upsampled_costs = fine.costs;
    std::lock_guard<std::mutex> lock(mutex_);
    frames_.at(task.frame).levels.erase(task.level + 1);
  }

  void Iterate(const LevelTask& task, impl::PassParams pass, int num_iterations,
               int source_stage) override {
    CpuLevel& level = Level(task);
    const impl::FrameView view = View(task, level, source_stage);
    const int first = pass.iteration;
    for (int it = first; it < first + num_iterations; ++it) {
      for (int color = 0; color < 2; ++color) {
        impl::PassParams p = pass;
        p.iteration = it;
        p.color = color;
        p.step = PassStep(it, color);
        p.perturbation = pass.perturbation * PerturbationScale(it);
        ParallelFor(
            0, task.K.height, [&](int y) { UpdateRow(view, p, y); }, num_threads_);
      }
    }
  }

  void RestoreDetails(const LevelTask& task, float margin) override {
    CpuLevel& level = Level(task);
    if (level.upsampled.empty()) return;
    const impl::FrameView view = View(task, level, -1);
    ForEachPixel(task, [&](int x, int y) {
      impl::RestoreDetail(view, level.upsampled.data(), level.upsampled_costs.data(), margin,
                          y * task.K.width + x);
    });
    level.upsampled.clear();
    level.upsampled.shrink_to_fit();
    level.upsampled_costs.clear();
    level.upsampled_costs.shrink_to_fit();
  }

  std::vector<impl::SupportPoint> SupportPoints(const LevelTask& task, int cell,
                                                float threshold) override {
    CpuLevel& level = Level(task);
    const impl::FrameView view = View(task, level, -1);
    const int cw = (task.K.width + cell - 1) / cell, ch = (task.K.height + cell - 1) / cell;
    std::vector<impl::SupportPoint> cells(static_cast<size_t>(cw) * ch);
    std::vector<uint8_t> found(cells.size(), 0);
    ParallelFor(
        0, ch,
        [&](int cy) {
          for (int cx = 0; cx < cw; ++cx) {
            found[cy * cw + cx] =
                impl::CellSupportPoint(view, cx, cy, cell, threshold, &cells[cy * cw + cx]);
          }
        },
        num_threads_);
    std::vector<impl::SupportPoint> out;
    for (size_t i = 0; i < cells.size(); ++i) {
      if (found[i]) out.push_back(cells[i]);
    }
    return out;
  }

  void SetPriors(const LevelTask& task, const std::vector<impl::Plane>& priors,
                 float adopt_threshold) override {
    CpuLevel& level = Level(task);
    level.priors = priors;
    const impl::FrameView view = View(task, level, -1);
    ForEachPixel(task, [&](int x, int y) {
      if (impl::AdoptPrior(view, view.priors, x, y, adopt_threshold)) InitializeCost(view, x, y);
    });
  }

  void SetSeeds(const LevelTask& task, const std::vector<impl::Plane>& seeds,
                float adopt_threshold) override {
    CpuLevel& level = Level(task);
    level.seeds = seeds;
    const impl::FrameView view = View(task, level, -1);
    ForEachPixel(task, [&](int x, int y) {
      if (impl::AdoptPrior(view, view.seeds, x, y, adopt_threshold)) InitializeCost(view, x, y);
    });
  }

  void ClearPriors(const LevelTask& task) override {
    CpuLevel& level = Level(task);
    level.priors.clear();
    level.priors.shrink_to_fit();
  }

  void Publish(const LevelTask& task, int stage) override {
    CpuLevel& level = Level(task);
    std::vector<float> depth(level.planes.size());
    for (size_t i = 0; i < depth.size(); ++i) depth[i] = level.planes[i].depth;
    std::lock_guard<std::mutex> lock(mutex_);
    frames_.at(task.frame).published[stage] = std::move(depth);
  }

  void Unpublish(int frame, int stage) override {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = frames_.find(frame);
    if (it != frames_.end()) it->second.published.erase(stage);
  }

  ImageU8 ConsistentViews(const LevelTask& task, int source_stage, float max_reprojection,
                          float max_relative_depth) override {
    CpuLevel& level = Level(task);
    const impl::FrameView view = View(task, level, source_stage);
    ImageU8 out(task.K.width, task.K.height, 1, 0);
    ParallelFor(
        0, task.K.height,
        [&](int y) {
          for (int x = 0; x < task.K.width; ++x) {
            out(x, y) = static_cast<uint8_t>(
                impl::ConsistentViews(view, x, y, max_reprojection, max_relative_depth));
          }
        },
        num_threads_);
    return out;
  }
  DepthNormalMaps Download(const LevelTask& task) override {
    CpuLevel& level = Level(task);
    const ImageU8* mask = Mask(task.frame, task.level);
    return ToMaps(task, level.planes.data(), level.costs.data(), level.views.data(),
                  mask != nullptr ? mask->data() : nullptr);
  }

  void Upload(const LevelTask& task, const DepthNormalMaps& maps) override {
    CpuLevel& level = Level(task);
    FromMaps(maps, level.planes.data());
    const impl::FrameView view = View(task, level, -1);
    InitializeCosts(task, view);
  }

  void Refine(const LevelTask& task, LevelRefiner& refiner) override {
    DepthNormalMaps maps = Download(task);
    LevelMaps lm;
    lm.frame = task.frame;
    lm.level = task.level;
    lm.camera = ToCamera(task.K);
    lm.image = &Image(task.frame, task.level);
    lm.depth = &maps.depth;
    lm.normal = &maps.normal;
    lm.cost = &maps.cost;
    lm.min_depth = task.min_depth;
    lm.max_depth = task.max_depth;
    refiner.Refine(lm);
    Upload(task, maps);
  }

  void Synchronize(const LevelTask&) override {}

 private:
  static void InitializeCost(const impl::FrameView& view, int x, int y) {
    impl::RefPatch patch;
    if (view.num_sources <= 4) {
      impl::InitializeCost<4>(view, x, y, patch);
    } else {
      impl::InitializeCost<impl::kMaxSources>(view, x, y, patch);
    }
  }

  void InitializeCosts(const LevelTask& task, const impl::FrameView& view) {
    ForEachPixel(task, [&](int x, int y) { InitializeCost(view, x, y); });
  }

  template <typename Fn>
  void ForEachPixel(const LevelTask& task, Fn&& fn) {
    ParallelFor(
        0, task.K.height,
        [&](int y) {
          for (int x = 0; x < task.K.width; ++x) fn(x, y);
        },
        num_threads_);
  }

  CpuLevel& Allocate(const LevelTask& task) {
    std::lock_guard<std::mutex> lock(mutex_);
    CpuLevel& level = frames_.at(task.frame).levels[task.level];
    const size_t n = static_cast<size_t>(task.K.width) * task.K.height;
    level.planes.assign(n, impl::Plane{0.f, 0.f, -1.f, 0.f});
    level.costs.assign(n, impl::kMaxCost);
    level.views.assign(n, 0u);
    return level;
  }

  CpuLevel& Level(const LevelTask& task) {
    std::lock_guard<std::mutex> lock(mutex_);
    return frames_.at(task.frame).levels.at(task.level);
  }

  const ImageU8& Image(int frame, int level) {
    std::lock_guard<std::mutex> lock(mutex_);
    return frames_.at(frame).pyramid.at(level);
  }

  const ImageU8* Mask(int frame, int level) {
    std::lock_guard<std::mutex> lock(mutex_);
    const CpuFrame& f = frames_.at(frame);
    return level < static_cast<int>(f.masks.size()) && !f.masks[level].empty() ? &f.masks[level]
                                                                               : nullptr;
  }

  impl::FrameView View(const LevelTask& task, CpuLevel& level, int source_stage) {
    std::lock_guard<std::mutex> lock(mutex_);
    FrameViewParts parts;
    const CpuFrame& ref = frames_.at(task.frame);
    parts.ref_image = ref.pyramid.at(task.level).data();
    parts.ref_pitch = task.K.width;
    parts.ref_mask =
        task.level < static_cast<int>(ref.masks.size()) && !ref.masks[task.level].empty()
            ? ref.masks[task.level].data()
            : nullptr;
    for (const SourceLink& s : task.sources) {
      const CpuFrame& src = frames_.at(s.frame);
      SourceParts sp;
      sp.image = src.pyramid.at(task.level).data();
      sp.values = src.values.at(task.level).data();
      sp.pitch = s.K.width;
      sp.mask = task.level < static_cast<int>(src.masks.size()) && !src.masks[task.level].empty()
                    ? src.masks[task.level].data()
                    : nullptr;
      if (source_stage >= 0) {
        const auto it = src.published.find(source_stage);
        sp.depth = it != src.published.end() ? it->second.data() : nullptr;
      }
      parts.sources.push_back(sp);
    }
    parts.planes = level.planes.data();
    parts.costs = level.costs.data();
    parts.views = level.views.data();
    parts.priors = level.priors.empty() ? nullptr : level.priors.data();
    parts.seeds = level.seeds.empty() ? nullptr : level.seeds.data();
    return BuildFrameView(task, parts);
  }

  int num_threads_;
  std::mutex
      mutex_;  // guards the maps' structure (the arrays themselves belong to one task at a time)
  std::map<int, CpuFrame> frames_;
};

}  // namespace

std::unique_ptr<Backend> CreateCpuBackend(const PatchMatchOptions& options) {
  return std::make_unique<CpuBackend>(options);
}

}  // namespace urbanmvs::mvs::internal
