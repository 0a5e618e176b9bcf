// The backends' common interface: one solve on one level's maps, in the backend's memory (host
// arrays for the CPU, device pointers for CUDA). The public GraphRefiner converts LevelMaps /
// DeviceLevelMaps into a SolveInput and picks the backend.
#pragma once

#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

#include "impl/level_view_impl.h"

namespace urbanmvs::refine::internal {

struct SolveInput {
  impl::LevelParams params;
  std::vector<impl::IterationParams> schedule;  // one entry per iteration
  impl::Plane* planes = nullptr;                // in/out, width * height
  const float* costs = nullptr;
  const uint8_t* image = nullptr;  // grey, image_pitch bytes per row
  int image_pitch = 0;
  // CUDA: the pointers are device memory and the work is queued on `stream` (a cudaStream_t);
  // otherwise they are host memory (the CUDA solver then uploads the inputs and downloads the
  // planes).
  bool device_memory = false;
  void* stream = nullptr;
};

struct SolveStats {
  bool valid = false;  // false: the numbers below were not computed (device solve without a report)
  int nodes = 0;
  int64_t edges = 0;
  double initial_energy = 0, final_energy = 0;
};

class Solver {
 public:
  virtual ~Solver() = default;
  // Refines input.planes in place with one primal-dual iteration per schedule entry. With `report`,
  // evaluates the energy before and after and counts nodes and edges (on the GPU this waits for the
  // stream).
  virtual SolveStats Solve(const SolveInput& input, bool report) = 0;
};

// The step multipliers of `iterations` iterations, geometric from t_first to t_last (computed on
// the host once, so that both backends use exactly the same numbers).
inline std::vector<impl::IterationParams> IterationSchedule(int iterations, float t_first,
                                                            float t_last) {
  std::vector<impl::IterationParams> schedule(static_cast<size_t>(iterations));
  const double ratio = iterations > 1
                           ? std::pow(static_cast<double>(t_last) / t_first, 1.0 / (iterations - 1))
                           : 1.0;
  for (int k = 0; k < iterations; ++k) {
    schedule[k].t = static_cast<float>(t_first * std::pow(ratio, k));
    schedule[k].theta = k + 1 < iterations ? static_cast<float>(ratio) : 1.f;
  }
  return schedule;
}

std::unique_ptr<Solver> CreateCpuSolver(int num_threads);
// Throws UnsupportedError in a build without CUDA or on a machine without a device.
std::unique_ptr<Solver> CreateCudaSolver();

}  // namespace urbanmvs::refine::internal
