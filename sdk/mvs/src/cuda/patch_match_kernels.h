// Launchers of the PatchMatch kernels (patch_match_kernels.cu). Plain host functions with plain-C++
// arguments, so that the backend (cuda_backend.cc) is ordinary C++ and nvcc never sees Eigen.
#pragma once

#include <cuda_runtime.h>

#include "impl/level_ops_impl.h"

namespace urbanmvs::mvs::internal::kernels {

// Raises the kernels' shared-memory limits; once per process before the first launch.
void Configure();

void Initialize(const impl::FrameView& f, const impl::SeedView& seeds, uint32_t step, cudaStream_t stream);
// Costs of the current hypotheses (all pixels, or those where only[i] != 0).
void InitializeCost(const impl::FrameView& f, const uint8_t* only, cudaStream_t stream);
void Upsample(const impl::FrameView& f, const impl::UpsampleParams& up, cudaStream_t stream);
// One checkerboard pass: the pixels of colour pass.color.
void Update(const impl::FrameView& f, const impl::PassParams& pass, cudaStream_t stream);
void RestoreDetails(const impl::FrameView& f, const impl::Plane* upsampled, const float* costs, float margin,
                    cudaStream_t stream);
void SupportPoints(const impl::FrameView& f, int cell, float threshold, int cells_x, int cells_y,
                   impl::SupportPoint* points, uint8_t* found, cudaStream_t stream);
void AdoptPriors(const impl::FrameView& f, float threshold, uint8_t* adopted, cudaStream_t stream);
void DepthOfPlanes(const impl::Plane* planes, float* depth, int n, cudaStream_t stream);

}  // namespace urbanmvs::mvs::internal::kernels
