// The CPU backend: every pass of the solve is a ParallelFor over image rows calling the shared
// per-pixel code of impl/. It is the reference the tests trust. Workspaces are kept for reuse (one
// per concurrent call, matched by size), so repeated calls on the same level size allocate nothing.
#include <mutex>
#include <stdexcept>
#include <vector>

#include "impl/graph_impl.h"
#include "impl/solver_impl.h"
#include "solver.h"
#include "urbanmvs/core/cpu_clones.h"
#include "urbanmvs/core/parallel.h"

namespace urbanmvs::refine::internal {
namespace {

// The iterations' row loops, most of a solve's time, in the copies of UMVS_CPU_CLONES: in the
// x86-64-v3 copy the edges' binary16 conversions are single instructions.
UMVS_CPU_CLONES void DualRow(const impl::LevelView& v, const impl::IterationParams& it, int y) {
  impl::WithSlots(v.p, [&](auto slots) {
    for (int i = y * v.p.width; i < (y + 1) * v.p.width; ++i)
      impl::DualUpdate<decltype(slots)::value>(v, it, i);
  });
}
UMVS_CPU_CLONES void PrimalRow(const impl::LevelView& v, const impl::IterationParams& it, int y) {
  for (int i = y * v.p.width; i < (y + 1) * v.p.width; ++i) impl::PrimalUpdate(v, it, i);
}

struct CpuWorkspace {
  int n = 0, degree = 0;
  std::vector<float> rho_hat, conf;
  std::vector<impl::Node> x, xbar;
  std::vector<impl::Steps> steps;
  std::vector<impl::Vec4f> acc;
  std::vector<uint8_t> node_degree, code;
  std::vector<impl::EdgeState> edges;
  std::vector<uint32_t> mask, in_count, in_start, in_edge;

  void Resize(int num_pixels, int max_degree) {
    n = num_pixels;
    degree = max_degree;
    const size_t np = static_cast<size_t>(n), ne = np * static_cast<size_t>(degree);
    rho_hat.resize(np);
    conf.resize(np);
    x.resize(np);
    xbar.resize(np);
    steps.resize(np);
    acc.resize(np);
    node_degree.resize(np);
    code.resize(ne);
    edges.resize(ne);
    mask.resize(np * impl::kMaskWords);
    in_count.resize(np + 1);
    in_start.resize(np + 1);
    in_edge.resize(ne);
  }
};

class CpuSolver final : public Solver {
 public:
  explicit CpuSolver(int num_threads) : num_threads_(num_threads) {}

  SolveStats Solve(const SolveInput& input, bool report) override {
    if (input.device_memory)
      throw std::logic_error("CpuSolver: device memory given to the CPU backend");
    const int w = input.params.width, h = input.params.height;
    std::unique_ptr<CpuWorkspace> ws = Acquire(w * h, input.params.max_degree);
    const impl::LevelView v =
        WorkspaceView(*ws, input.params, input.planes, input.costs, input.image, input.image_pitch);
    auto rows = [&](auto&& fn) {
      ParallelFor(
          0, h,
          [&](int y) {
            for (int i = y * w; i < (y + 1) * w; ++i) fn(i);
          },
          num_threads_);
    };
    rows([&](int i) { impl::InitializePixel(v, i); });
    impl::WithSlots(v.p, [&](auto slots) {
      rows([&](int i) { impl::BuildEdges<decltype(slots)::value>(v, i); });
    });
    SolveStats stats;
    if (report) stats.initial_energy = Energy(v);  // at the input
    impl::WithSlots(v.p, [&](auto slots) {
      rows([&](int i) { impl::RobustStart<decltype(slots)::value>(v, i); });
    });
    rows([&](int i) { impl::CountInEdges(v, i); });
    v.in_count[v.n] = 0;
    uint32_t total = 0;
    for (int i = 0; i <= v.n; ++i) {
      v.in_start[i] = total;
      total += v.in_count[i];
    }
    rows([&](int i) { impl::FillInEdges(v, i); });
    rows([&](int i) { impl::ComputeSteps(v, i); });

    if (report) {
      stats.valid = true;
      stats.edges = total;
      for (int i = 0; i < v.n; ++i) stats.nodes += impl::IsNode(v, i) ? 1 : 0;
    }
    for (const impl::IterationParams& it : input.schedule) {
      ParallelFor(
          0, h, [&](int y) { DualRow(v, it, y); }, num_threads_);
      ParallelFor(
          0, h, [&](int y) { PrimalRow(v, it, y); }, num_threads_);
    }
    if (report) stats.final_energy = Energy(v);
    rows([&](int i) { impl::OutputPixel(v, i); });
    Release(std::move(ws));
    return stats;
  }

 private:
  // Per-row partial sums in double, added in row order: the same total on any number of threads.
  double Energy(const impl::LevelView& v) const {
    const int w = v.p.width, h = v.p.height;
    std::vector<double> row_sum(static_cast<size_t>(h), 0.0);
    ParallelFor(
        0, h,
        [&](int y) {
          double s = 0;
          for (int i = y * w; i < (y + 1) * w; ++i) s += impl::PixelEnergy(v, i);
          row_sum[y] = s;
        },
        num_threads_);
    double total = 0;
    for (double s : row_sum) total += s;
    return total / static_cast<double>(v.n);
  }

  std::unique_ptr<CpuWorkspace> Acquire(int n, int degree) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      for (size_t k = 0; k < free_.size(); ++k) {
        if (free_[k]->n == n && free_[k]->degree == degree) {
          std::unique_ptr<CpuWorkspace> ws = std::move(free_[k]);
          free_.erase(free_.begin() + static_cast<long>(k));
          return ws;
        }
      }
    }
    auto ws = std::make_unique<CpuWorkspace>();
    ws->Resize(n, degree);
    return ws;
  }

  void Release(std::unique_ptr<CpuWorkspace> ws) {
    std::lock_guard<std::mutex> lock(mutex_);
    free_.push_back(std::move(ws));
    // Keep a few recent ones (the pyramid's levels, a few concurrent callers); drop the oldest.
    constexpr size_t kMaxKept = 8;
    if (free_.size() > kMaxKept) free_.erase(free_.begin());
  }

  int num_threads_;
  std::mutex mutex_;
  std::vector<std::unique_ptr<CpuWorkspace>> free_;
};

}  // namespace

std::unique_ptr<Solver> CreateCpuSolver(int num_threads) {
  return std::make_unique<CpuSolver>(num_threads);
}

}  // namespace urbanmvs::refine::internal
