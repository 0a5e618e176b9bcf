// The CUDA backend: the same primitives as the CPU backend, each a kernel (patch_match_kernels.cu)
// over the pixels of one frame at one level calling the shared per-pixel code of impl/. Memory
// layout on the device, per frame and level: images as pitched 8-bit buffers; planes as float4 {nx,
// ny, nz, depth}, costs float, views uint32, all row-major width * height. Each scheduler worker
// owns a stream; a task's kernels run on its worker's stream and the task ends with a stream
// synchronization, so frames finished by one worker are complete for all others.
#include <cuda_runtime.h>

#include <map>
#include <mutex>

#include "backend.h"
#include "cuda/patch_match_kernels.h"
#include "frame_view_builder.h"
#include "urbanmvs/cuda/check.h"
#include "urbanmvs/cuda/device_buffer.h"
#include "urbanmvs/gpu/device.h"

namespace urbanmvs::mvs::internal {
namespace {

using cuda::DeviceBuffer;
using cuda::DeviceImageU8;

struct CudaLevel {
  DeviceBuffer<impl::Plane> planes;
  DeviceBuffer<float> costs;
  DeviceBuffer<uint32_t> views;
  DeviceBuffer<impl::Plane> priors;
  DeviceBuffer<impl::Plane> seeds;
  DeviceBuffer<impl::Plane> upsampled;
  DeviceBuffer<float> upsampled_costs;
};

struct CudaFrame {
  std::vector<DeviceImageU8> pyramid;
  std::vector<ImageU8> host_pyramid;         // the refiner's guide images on the host path
  std::vector<DeviceBuffer<uint8_t>> masks;  // empty = no mask
  std::map<int, CudaLevel> levels;
  std::map<int, DeviceBuffer<float>> published;
};

class CudaBackend final : public Backend {
 public:
  explicit CudaBackend(const PatchMatchOptions& options)
      : kernels_(options.cuda_exact_arithmetic ? kernels::ExactKernels()
                                               : kernels::DefaultKernels()),
        streams_(options.gpu_streams) {
    gpu::RequireCudaDevice();
    kernels_.configure();
  }

  ~CudaBackend() override {
    cudaDeviceSynchronize();
    frames_.clear();
  }

  void AddFrame(int frame, std::vector<ImageU8> pyramid, std::vector<ImageU8> masks) override {
    cudaStream_t stream = streams_[0];
    CudaFrame f;
    for (const ImageU8& img : pyramid) {
      f.pyramid.emplace_back(img.data(), img.width(), img.height(), stream);
    }
    for (const ImageU8& m : masks) {
      DeviceBuffer<uint8_t> buf(m.size(), stream);
      buf.Upload(m.data(), m.size(), stream);
      f.masks.push_back(std::move(buf));
    }
    f.host_pyramid = std::move(pyramid);
    cuda::WaitFor(stream);
    std::lock_guard<std::mutex> lock(mutex_);
    frames_[frame] = std::move(f);
  }

  void RemoveFrame(int frame) override {
    std::lock_guard<std::mutex> lock(mutex_);
    frames_.erase(frame);
  }

  void Initialize(const LevelTask& task, const impl::SeedView& seeds, uint32_t step) override {
    cudaStream_t stream = Stream(task);
    CudaLevel& level = Allocate(task);
    const impl::FrameView view = View(task, level, -1);
    const size_t n = NumPixels(task);
    DeviceBuffer<float> depth, normal;
    impl::SeedView dev = seeds;
    if (seeds.depth != nullptr) {
      depth = DeviceBuffer<float>(n, stream);
      normal = DeviceBuffer<float>(3 * n, stream);
      depth.Upload(seeds.depth, n, stream);
      normal.Upload(seeds.normal, 3 * n, stream);
      dev.depth = depth.data();
      dev.normal = normal.data();
    }
    kernels_.initialize(view, dev, step, stream);
    InitializeCosts(task, view, nullptr);
    cuda::WaitFor(stream);  // the seed buffers die here
  }

  void Upsample(const LevelTask& task, const impl::UpsampleParams& params) override {
    cudaStream_t stream = Stream(task);
    CudaLevel& fine = Allocate(task);
    impl::UpsampleParams p = params;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      p.coarse = frames_.at(task.frame).levels.at(task.level + 1).planes.data();
    }
    const impl::FrameView view = View(task, fine, -1);
    kernels_.upsample(view, p, stream);
    InitializeCosts(task, view, nullptr);
    const size_t n = NumPixels(task);
    fine.upsampled = DeviceBuffer<impl::Plane>(n, stream);
    fine.upsampled_costs = DeviceBuffer<float>(n, stream);
    fine.upsampled.CopyFrom(fine.planes, stream);
    fine.upsampled_costs.CopyFrom(fine.costs, stream);
    cuda::WaitFor(stream);
    std::lock_guard<std::mutex> lock(mutex_);
    frames_.at(task.frame).levels.erase(task.level + 1);
  }

  void Iterate(const LevelTask& task, impl::PassParams pass, int num_iterations,
               int source_stage) override {
    cudaStream_t stream = Stream(task);
    CudaLevel& level = Level(task);
    const impl::FrameView view = View(task, level, source_stage);
    const int first = pass.iteration;
    for (int it = first; it < first + num_iterations; ++it) {
      for (int color = 0; color < 2; ++color) {
        impl::PassParams p = pass;
        p.iteration = it;
        p.color = color;
        p.step = PassStep(it, color);
        p.perturbation = pass.perturbation * PerturbationScale(it);
        kernels_.update(view, p, stream);
      }
    }
  }

  void RestoreDetails(const LevelTask& task, float margin) override {
    cudaStream_t stream = Stream(task);
    CudaLevel& level = Level(task);
    if (level.upsampled.empty()) return;
    const impl::FrameView view = View(task, level, -1);
    kernels_.restore_details(view, level.upsampled.data(), level.upsampled_costs.data(), margin,
                             stream);
    level.upsampled = DeviceBuffer<impl::Plane>();
    level.upsampled_costs = DeviceBuffer<float>();
  }

  std::vector<impl::SupportPoint> SupportPoints(const LevelTask& task, int cell,
                                                float threshold) override {
    cudaStream_t stream = Stream(task);
    CudaLevel& level = Level(task);
    const impl::FrameView view = View(task, level, -1);
    const int cw = (task.K.width + cell - 1) / cell, ch = (task.K.height + cell - 1) / cell;
    const size_t n = static_cast<size_t>(cw) * ch;
    DeviceBuffer<impl::SupportPoint> points(n, stream);
    DeviceBuffer<uint8_t> found(n, stream);
    kernels_.support_points(view, cell, threshold, cw, ch, points.data(), found.data(), stream);
    std::vector<impl::SupportPoint> host_points(n);
    std::vector<uint8_t> host_found(n);
    points.Download(host_points.data(), n, stream);
    found.Download(host_found.data(), n, stream);
    cuda::WaitFor(stream);
    std::vector<impl::SupportPoint> out;
    for (size_t i = 0; i < n; ++i) {
      if (host_found[i]) out.push_back(host_points[i]);
    }
    return out;
  }

  void SetPriors(const LevelTask& task, const std::vector<impl::Plane>& priors,
                 float adopt_threshold) override {
    cudaStream_t stream = Stream(task);
    CudaLevel& level = Level(task);
    const size_t n = NumPixels(task);
    level.priors = DeviceBuffer<impl::Plane>(n, stream);
    level.priors.Upload(priors.data(), n, stream);
    const impl::FrameView view = View(task, level, -1);
    DeviceBuffer<uint8_t> adopted(n, stream);
    kernels_.adopt_priors(view, view.priors, adopt_threshold, adopted.data(), stream);
    InitializeCosts(task, view, adopted.data());
    cuda::WaitFor(stream);  // `priors` (host) and `adopted` die here
  }

  void ClearPriors(const LevelTask& task) override {
    Level(task).priors = DeviceBuffer<impl::Plane>();
  }

  void SetSeeds(const LevelTask& task, const std::vector<impl::Plane>& seeds,
                float adopt_threshold) override {
    cudaStream_t stream = Stream(task);
    CudaLevel& level = Level(task);
    const size_t n = NumPixels(task);
    level.seeds = DeviceBuffer<impl::Plane>(n, stream);
    level.seeds.Upload(seeds.data(), n, stream);
    const impl::FrameView view = View(task, level, -1);
    DeviceBuffer<uint8_t> adopted(n, stream);
    kernels_.adopt_priors(view, view.seeds, adopt_threshold, adopted.data(), stream);
    InitializeCosts(task, view, adopted.data());
    cuda::WaitFor(stream);
  }

  void Publish(const LevelTask& task, int stage) override {
    cudaStream_t stream = Stream(task);
    CudaLevel& level = Level(task);
    const int n = static_cast<int>(NumPixels(task));
    DeviceBuffer<float> depth(n, stream);
    kernels_.depth_of_planes(level.planes.data(), depth.data(), n, stream);
    cuda::WaitFor(stream);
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
    cudaStream_t stream = Stream(task);
    CudaLevel& level = Level(task);
    const impl::FrameView view = View(task, level, source_stage);
    const size_t n = NumPixels(task);
    DeviceBuffer<uint8_t> counts(n, stream);
    kernels_.consistent_views(view, max_reprojection, max_relative_depth, counts.data(), stream);
    ImageU8 out(task.K.width, task.K.height, 1, 0);
    counts.Download(out.data(), n, stream);
    cuda::WaitFor(stream);
    return out;
  }
  DepthNormalMaps Download(const LevelTask& task) override {
    cudaStream_t stream = Stream(task);
    CudaLevel& level = Level(task);
    const size_t n = NumPixels(task);
    std::vector<impl::Plane> planes(n);
    std::vector<float> costs(n);
    std::vector<uint32_t> views(n);
    level.planes.Download(planes.data(), n, stream);
    level.costs.Download(costs.data(), n, stream);
    level.views.Download(views.data(), n, stream);
    std::vector<uint8_t> mask;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      const CudaFrame& f = frames_.at(task.frame);
      if (task.level < static_cast<int>(f.masks.size())) {
        mask.resize(n);
        f.masks[task.level].Download(mask.data(), n, stream);
      }
    }
    cuda::WaitFor(stream);
    return ToMaps(task, planes.data(), costs.data(), views.data(),
                  mask.empty() ? nullptr : mask.data());
  }

  void Upload(const LevelTask& task, const DepthNormalMaps& maps) override {
    cudaStream_t stream = Stream(task);
    CudaLevel& level = Level(task);
    const size_t n = NumPixels(task);
    std::vector<impl::Plane> planes(n);
    level.planes.Download(planes.data(), n, stream);
    cuda::WaitFor(stream);
    FromMaps(maps, planes.data());
    level.planes.Upload(planes.data(), n, stream);
    InitializeCosts(task, View(task, level, -1), nullptr);
    cuda::WaitFor(stream);
  }

  void Refine(const LevelTask& task, LevelRefiner& refiner) override {
    CudaLevel& level = Level(task);
    DeviceLevelMaps dm;
    dm.frame = task.frame;
    dm.level = task.level;
    dm.width = task.K.width;
    dm.height = task.K.height;
    dm.fx = task.K.fx;
    dm.fy = task.K.fy;
    dm.cx = task.K.cx;
    dm.cy = task.K.cy;
    dm.planes = reinterpret_cast<float*>(level.planes.data());
    dm.costs = level.costs.data();
    dm.min_depth = task.min_depth;
    dm.max_depth = task.max_depth;
    dm.stream = Stream(task);
    const ImageU8* host_image;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      const CudaFrame& f = frames_.at(task.frame);
      host_image = &f.host_pyramid.at(task.level);
      dm.image = f.pyramid.at(task.level).data();
      dm.image_pitch = static_cast<int>(f.pyramid.at(task.level).pitch());
    }
    if (refiner.RefineOnDevice(dm)) {
      InitializeCosts(task, View(task, level, -1), nullptr);
      return;
    }
    DepthNormalMaps maps = Download(task);
    LevelMaps lm;
    lm.frame = task.frame;
    lm.level = task.level;
    lm.camera = ToCamera(task.K);
    lm.image = host_image;
    lm.depth = &maps.depth;
    lm.normal = &maps.normal;
    lm.cost = &maps.cost;
    lm.min_depth = task.min_depth;
    lm.max_depth = task.max_depth;
    refiner.Refine(lm);
    Upload(task, maps);
  }

  void Synchronize(const LevelTask& task) override { cuda::WaitFor(Stream(task)); }

 private:
  cudaStream_t Stream(const LevelTask& task) const {
    return streams_[static_cast<size_t>(task.worker) % streams_.size()];
  }
  static size_t NumPixels(const LevelTask& task) {
    return static_cast<size_t>(task.K.width) * task.K.height;
  }

  void InitializeCosts(const LevelTask& task, const impl::FrameView& view, const uint8_t* only) {
    kernels_.initialize_cost(view, only, Stream(task));
  }

  CudaLevel& Allocate(const LevelTask& task) {
    cudaStream_t stream = Stream(task);
    const size_t n = NumPixels(task);
    CudaLevel level;
    level.planes = DeviceBuffer<impl::Plane>(n, stream);
    level.costs = DeviceBuffer<float>(n, stream);
    level.views = DeviceBuffer<uint32_t>(n, stream);
    UMVS_CUDA_CHECK(cudaMemsetAsync(level.views.data(), 0, n * sizeof(uint32_t), stream));
    std::lock_guard<std::mutex> lock(mutex_);
    CudaLevel& slot = frames_.at(task.frame).levels[task.level];
    slot = std::move(level);
    return slot;
  }

  CudaLevel& Level(const LevelTask& task) {
    std::lock_guard<std::mutex> lock(mutex_);
    return frames_.at(task.frame).levels.at(task.level);
  }

  impl::FrameView View(const LevelTask& task, CudaLevel& level, int source_stage) {
    std::lock_guard<std::mutex> lock(mutex_);
    FrameViewParts parts;
    const CudaFrame& ref = frames_.at(task.frame);
    const DeviceImageU8& image = ref.pyramid.at(task.level);
    parts.ref_image = image.data();
    parts.ref_pitch = static_cast<int>(image.pitch());
    parts.ref_texture = image.texture();
    parts.ref_mask =
        task.level < static_cast<int>(ref.masks.size()) ? ref.masks[task.level].data() : nullptr;
    for (const SourceLink& s : task.sources) {
      const CudaFrame& src = frames_.at(s.frame);
      const DeviceImageU8& simg = src.pyramid.at(task.level);
      SourceParts sp;
      sp.image = simg.data();
      sp.pitch = static_cast<int>(simg.pitch());
      sp.texture = simg.texture();
      sp.mask =
          task.level < static_cast<int>(src.masks.size()) ? src.masks[task.level].data() : nullptr;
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

  const kernels::KernelSet& kernels_;
  cuda::StreamSet streams_;  // before frames_: their buffers are freed on these streams
  std::mutex mutex_;
  std::map<int, CudaFrame> frames_;
};

}  // namespace

std::unique_ptr<Backend> CreateCudaBackend(const PatchMatchOptions& options) {
  return std::make_unique<CudaBackend>(options);
}

}  // namespace urbanmvs::mvs::internal
