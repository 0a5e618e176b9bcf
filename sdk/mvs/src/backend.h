// The primitives a PatchMatch backend provides. The schedule (which primitive runs when, for which
// frame and level) lives in the pipeline and is the same for every backend; a backend only stores
// the per-frame maps and runs the per-pixel code of impl/ over them, on threads (cpu/) or on the
// GPU (cuda/).
#pragma once

#include <memory>
#include <vector>

#include "impl/level_ops_impl.h"
#include "urbanmvs/core/image.h"
#include "urbanmvs/core/maps.h"
#include "urbanmvs/mvs/level_refiner.h"
#include "urbanmvs/mvs/patch_match_options.h"

namespace urbanmvs::mvs::internal {

// One source view of a task: another frame of the sequence at the same level.
struct SourceLink {
  int frame = 0;
  hd::Intrinsics K;
  hd::Rigid T_src_ref;
};

// What a primitive works on: one frame at one pyramid level, with its source views.
struct LevelTask {
  int frame = 0;
  int level = 0;   // 0 = full resolution
  int worker = 0;  // the scheduler's worker running it (a backend may keep per-worker resources)
  hd::Intrinsics K;
  std::vector<SourceLink> sources;
  float min_depth = 0, max_depth = 0;
  // The ground hypothesis in this frame's camera (impl::FrameView); height 0 = none.
  hd::Vec3f ground_normal{0.f, -1.f, 0.f};
  float ground_height = 0.f;
  float ground_floor = 0.f;
  impl::CostParams cost;
  uint32_t key0 = 0, key1 = 0;
};

class Backend {
 public:
  virtual ~Backend() = default;

  // Frame images: grey pyramid (finest first) and optional masks of the same sizes (empty = none).
  virtual void AddFrame(int frame, std::vector<ImageU8> pyramid, std::vector<ImageU8> masks) = 0;
  // Drops everything stored for the frame (images, maps, published depths).
  virtual void RemoveFrame(int frame) = 0;

  // Initial hypotheses at the coarsest level: seeds (depth 0 = none) or random; costs evaluated.
  virtual void Initialize(const LevelTask& task, const impl::SeedView& seeds, uint32_t step) = 0;
  // Hypotheses at `task.level` from the frame's maps at task.level + 1 (joint bilateral
  // upsampling); keeps the upsampled planes and costs for RestoreDetails() and releases the coarser
  // level.
  virtual void Upsample(const LevelTask& task, const impl::UpsampleParams& params) = 0;
  // `num_iterations` red-black iterations with pass parameters `pass` (iteration index counts up
  // from pass.iteration). Geometric passes read the sources' depth published at `source_stage`.
  virtual void Iterate(const LevelTask& task, impl::PassParams pass, int num_iterations,
                       int source_stage) = 0;
  virtual void RestoreDetails(const LevelTask& task, float margin) = 0;
  virtual std::vector<impl::SupportPoint> SupportPoints(const LevelTask& task, int cell,
                                                        float threshold) = 0;
  // Per-pixel prior planes (depth 0 = none); pixels with cost >= threshold restart from their
  // prior.
  virtual void SetPriors(const LevelTask& task, const std::vector<impl::Plane>& priors,
                         float adopt_threshold) = 0;
  virtual void ClearPriors(const LevelTask& task) = 0;
  // Per-pixel seed planes of this level (depth 0 = none), kept until the level is released: the
  // seed prior of every pass. Pixels whose cost is >= adopt_threshold restart from their seed.
  virtual void SetSeeds(const LevelTask& task, const std::vector<impl::Plane>& seeds,
                        float adopt_threshold) = 0;
  // A snapshot of the current depth for the neighbours' geometric passes.
  virtual void Publish(const LevelTask& task, int stage) = 0;
  virtual void Unpublish(int frame, int stage) = 0;

  // Per pixel, impl::ConsistentViews of the current depth against the sources' depth published at
  // `source_stage` (fusion's check; the seed fallback's evidence).
  virtual ImageU8 ConsistentViews(const LevelTask& task, int source_stage, float max_reprojection,
                                  float max_relative_depth) = 0;
  virtual DepthNormalMaps Download(const LevelTask& task) = 0;
  // Replaces the hypotheses (e.g. refined ones) and re-evaluates their costs.
  virtual void Upload(const LevelTask& task, const DepthNormalMaps& maps) = 0;
  // Runs `refiner` on the maps in place (on the device when the refiner supports it).
  virtual void Refine(const LevelTask& task, LevelRefiner& refiner) = 0;
  // Waits for the task's work to finish (no-op on the CPU).
  virtual void Synchronize(const LevelTask& task) = 0;
};

std::unique_ptr<Backend> CreateCpuBackend(const PatchMatchOptions& options);
// Throws UnsupportedError in a build without CUDA or without a device.
std::unique_ptr<Backend> CreateCudaBackend(const PatchMatchOptions& options);

}  // namespace urbanmvs::mvs::internal
