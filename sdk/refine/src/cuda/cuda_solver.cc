// The CUDA backend: the same passes as the CPU backend (cpu_solver.cc), each a kernel of
// refine_kernels.cu, all queued on the caller's stream with no host synchronization unless a report
// is asked for. Device memory per level (D = max_neighbors edge slots per pixel, layout in
// impl/level_view_impl.h): 13 D + 97 bytes per pixel (163 MB at 1226x370, D = 20), cached in
// workspaces matched by size, so that a call allocates nothing once the pyramid's sizes were seen.
// Workspace memory is allocated and freed on the solver's own stream (callers' streams may be
// destroyed before the solver), and a workspace may be used from different streams in turn (one per
// PatchMatch worker): the event recorded after each allocation and each use orders the next user
// after it.
#include <cuda_runtime.h>

#include <algorithm>
#include <mutex>
#include <vector>

#include "cuda/refine_kernels.h"
#include "solver.h"
#include "urbanmvs/cuda/check.h"
#include "urbanmvs/cuda/device_buffer.h"
#include "urbanmvs/gpu/device.h"

namespace urbanmvs::refine::internal {
namespace {

using cuda::DeviceBuffer;

struct CudaWorkspace {
  int n = 0, degree = 0;
  cudaEvent_t done = nullptr;
  DeviceBuffer<float> rho_hat, conf;
  DeviceBuffer<impl::Node> x, xbar;
  DeviceBuffer<impl::Steps> steps;
  DeviceBuffer<impl::Vec4f> acc;
  DeviceBuffer<uint8_t> node_degree, code;
  DeviceBuffer<impl::EdgeState> edges;
  DeviceBuffer<uint32_t> mask, in_count, in_start, in_edge;
  DeviceBuffer<uint8_t> scan_temp;
  DeviceBuffer<double> energy;
  DeviceBuffer<unsigned int> nodes;
  // Inputs of host-memory calls (allocated on first such call).
  DeviceBuffer<impl::Plane> planes;
  DeviceBuffer<float> costs;
  DeviceBuffer<uint8_t> image;

  CudaWorkspace(int num_pixels, int max_degree, cudaStream_t stream)
      : n(num_pixels), degree(max_degree) {
    const size_t np = static_cast<size_t>(n), ne = np * static_cast<size_t>(degree);
    rho_hat = DeviceBuffer<float>(np, stream);
    conf = DeviceBuffer<float>(np, stream);
    x = DeviceBuffer<impl::Node>(np, stream);
    xbar = DeviceBuffer<impl::Node>(np, stream);
    steps = DeviceBuffer<impl::Steps>(np, stream);
    acc = DeviceBuffer<impl::Vec4f>(np, stream);
    node_degree = DeviceBuffer<uint8_t>(np, stream);
    code = DeviceBuffer<uint8_t>(ne, stream);
    edges = DeviceBuffer<impl::EdgeState>(ne, stream);
    mask = DeviceBuffer<uint32_t>(np * impl::kMaskWords, stream);
    in_count = DeviceBuffer<uint32_t>(np + 1, stream);
    in_start = DeviceBuffer<uint32_t>(np + 1, stream);
    in_edge = DeviceBuffer<uint32_t>(ne, stream);
    scan_temp = DeviceBuffer<uint8_t>(std::max<size_t>(kernels::ScanTempBytes(n), 16), stream);
    energy = DeviceBuffer<double>(1, stream);
    nodes = DeviceBuffer<unsigned int>(1, stream);
    // The last count stays 0 forever: the scan's last entry is then the number of edges.
    UMVS_CUDA_CHECK(cudaMemsetAsync(in_count.data() + n, 0, sizeof(uint32_t), stream));
    UMVS_CUDA_CHECK(cudaEventCreateWithFlags(&done, cudaEventDisableTiming));
  }
  ~CudaWorkspace() {
    if (done != nullptr) {
      cudaEventSynchronize(done);
      cudaEventDestroy(done);
    }
  }
  CudaWorkspace(const CudaWorkspace&) = delete;
  CudaWorkspace& operator=(const CudaWorkspace&) = delete;
};

class CudaSolver final : public Solver {
 public:
  CudaSolver() : own_stream_(1) {}

  ~CudaSolver() override {
    cudaDeviceSynchronize();
    free_.clear();
  }

  SolveStats Solve(const SolveInput& input, bool report) override {
    cudaStream_t stream =
        input.device_memory ? static_cast<cudaStream_t>(input.stream) : own_stream_[0];
    const int w = input.params.width, h = input.params.height;
    const size_t n = static_cast<size_t>(w) * h;
    std::unique_ptr<CudaWorkspace> ws =
        Acquire(static_cast<int>(n), input.params.max_degree, stream);

    impl::Plane* planes = input.planes;
    const float* costs = input.costs;
    const uint8_t* image = input.image;
    int pitch = input.image_pitch;
    if (!input.device_memory) {
      if (ws->planes.empty()) {
        ws->planes = DeviceBuffer<impl::Plane>(n, own_stream_[0]);
        ws->costs = DeviceBuffer<float>(n, own_stream_[0]);
        ws->image = DeviceBuffer<uint8_t>(n, own_stream_[0]);
        UMVS_CUDA_CHECK(cudaEventRecord(ws->done, own_stream_[0]));
        UMVS_CUDA_CHECK(cudaStreamWaitEvent(stream, ws->done, 0));
      }
      ws->planes.Upload(input.planes, n, stream);
      ws->costs.Upload(input.costs, n, stream);
      UMVS_CUDA_CHECK(cudaMemcpy2DAsync(ws->image.data(), w, input.image, input.image_pitch, w, h,
                                        cudaMemcpyHostToDevice, stream));
      planes = ws->planes.data();
      costs = ws->costs.data();
      image = ws->image.data();
      pitch = w;
    }
    const impl::LevelView v = WorkspaceView(*ws, input.params, planes, costs, image, pitch);

    SolveStats stats;
    uint32_t edges = 0;
    unsigned int nodes = 0;
    double initial = 0, final_energy = 0;
    kernels::Initialize(v, stream);
    kernels::BuildEdges(v, stream);
    if (report) {  // at the input
      kernels::CountNodes(v, ws->nodes.data(), stream);
      kernels::Energy(v, ws->energy.data(), stream);
      UMVS_CUDA_CHECK(cudaMemcpyAsync(&initial, ws->energy.data(), sizeof(double),
                                      cudaMemcpyDeviceToHost, stream));
      UMVS_CUDA_CHECK(cudaMemcpyAsync(&nodes, ws->nodes.data(), sizeof(unsigned int),
                                      cudaMemcpyDeviceToHost, stream));
    }
    kernels::RobustStart(v, stream);
    kernels::CountInEdges(v, stream);
    kernels::ScanInEdges(v, ws->scan_temp.data(), ws->scan_temp.size(), stream);
    kernels::FillInEdges(v, stream);
    kernels::ComputeSteps(v, stream);
    if (report) {
      UMVS_CUDA_CHECK(cudaMemcpyAsync(&edges, v.in_start + n, sizeof(uint32_t),
                                      cudaMemcpyDeviceToHost, stream));
    }
    kernels::Iterate(v, input.schedule.data(), static_cast<int>(input.schedule.size()), stream);
    if (report) {
      kernels::Energy(v, ws->energy.data(), stream);
      UMVS_CUDA_CHECK(cudaMemcpyAsync(&final_energy, ws->energy.data(), sizeof(double),
                                      cudaMemcpyDeviceToHost, stream));
    }
    kernels::Output(v, stream);
    if (!input.device_memory) ws->planes.Download(input.planes, n, stream);
    UMVS_CUDA_CHECK(cudaEventRecord(ws->done, stream));
    // Host results (downloads, report) must be complete before returning; device calls stay async.
    if (report || !input.device_memory) cuda::WaitFor(stream);
    if (report) {
      stats.valid = true;
      stats.nodes = static_cast<int>(nodes);
      stats.edges = edges;
      stats.initial_energy = initial / static_cast<double>(n);
      stats.final_energy = final_energy / static_cast<double>(n);
    }
    Release(std::move(ws));
    return stats;
  }

 private:
  std::unique_ptr<CudaWorkspace> Acquire(int n, int degree, cudaStream_t stream) {
    std::unique_ptr<CudaWorkspace> ws;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      for (size_t k = 0; k < free_.size(); ++k) {
        if (free_[k]->n == n && free_[k]->degree == degree) {
          ws = std::move(free_[k]);
          free_.erase(free_.begin() + static_cast<long>(k));
          break;
        }
      }
    }
    if (!ws) {
      ws = std::make_unique<CudaWorkspace>(n, degree, own_stream_[0]);
      UMVS_CUDA_CHECK(cudaEventRecord(ws->done, own_stream_[0]));
    }
    // First the allocation, or the previous user's work on it (maybe on another stream).
    UMVS_CUDA_CHECK(cudaStreamWaitEvent(stream, ws->done, 0));
    return ws;
  }

  void Release(std::unique_ptr<CudaWorkspace> ws) {
    std::unique_ptr<CudaWorkspace> evicted;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      free_.push_back(std::move(ws));
      // The three pyramid levels of a few concurrent PatchMatch workers; the oldest goes first (its
      // destructor waits for its last use).
      constexpr size_t kMaxKept = 12;
      if (free_.size() > kMaxKept) {
        evicted = std::move(free_.front());
        free_.erase(free_.begin());
      }
    }
  }

  cuda::StreamSet own_stream_;  // before free_: the workspaces free their buffers on it
  std::mutex mutex_;
  std::vector<std::unique_ptr<CudaWorkspace>> free_;
};

}  // namespace

std::unique_ptr<Solver> CreateCudaSolver() { return std::make_unique<CudaSolver>(); }

}  // namespace urbanmvs::refine::internal
