// Launchers of the refiner's kernels (refine_kernels.cu): plain host functions over an
// impl::LevelView of device pointers, each one kernel over the pixels calling the shared per-pixel
// code of impl/, queued on `stream`. The host logic (cuda_solver.cc) stays ordinary C++ and nvcc
// never sees Eigen.
#pragma once

#include <cuda_runtime.h>

#include <cstddef>

#include "impl/level_view_impl.h"

namespace urbanmvs::refine::internal::kernels {

void Initialize(const impl::LevelView& v, cudaStream_t stream);
void BuildEdges(const impl::LevelView& v, cudaStream_t stream);
void RobustStart(const impl::LevelView& v, cudaStream_t stream);
void CountInEdges(const impl::LevelView& v, cudaStream_t stream);
// Bytes of temporary storage ScanInEdges needs for a level of n pixels.
size_t ScanTempBytes(int n);
// in_start = exclusive scan of in_count (n + 1 entries; in_count[n] must be 0).
void ScanInEdges(const impl::LevelView& v, void* temp, size_t temp_bytes, cudaStream_t stream);
void FillInEdges(const impl::LevelView& v, cudaStream_t stream);
void ComputeSteps(const impl::LevelView& v, cudaStream_t stream);
// One primal-dual iteration per schedule entry (host memory): two kernels each (duals, then
// primal).
void Iterate(const impl::LevelView& v, const impl::IterationParams* schedule, int iterations,
             cudaStream_t stream);
// *sum = sum over pixels of PixelEnergy (double, device memory; zeroed here first).
void Energy(const impl::LevelView& v, double* sum, cudaStream_t stream);
// *count = number of nodes (device memory; zeroed here first).
void CountNodes(const impl::LevelView& v, unsigned int* count, cudaStream_t stream);
void Output(const impl::LevelView& v, cudaStream_t stream);

}  // namespace urbanmvs::refine::internal::kernels
