// Launchers of the PatchMatch kernels (patch_match_kernels.cu). Plain host functions with plain-C++
// arguments, so that the backend (cuda_backend.cc) is ordinary C++ and nvcc never sees Eigen.
#pragma once

#include <cuda_runtime.h>

#include "impl/level_ops_impl.h"

namespace urbanmvs::mvs::internal::kernels {

// The kernels of the CUDA backend, as a table so that the backend can pick a build of them.
struct KernelSet {
  // Raises the kernels' shared-memory limits; once per process before the first launch.
  void (*configure)();
  void (*initialize)(const impl::FrameView& f, const impl::SeedView& seeds, uint32_t step,
                     cudaStream_t stream);
  // Costs of the current hypotheses (all pixels, or those where only[i] != 0).
  void (*initialize_cost)(const impl::FrameView& f, const uint8_t* only, cudaStream_t stream);
  void (*upsample)(const impl::FrameView& f, const impl::UpsampleParams& up, cudaStream_t stream);
  // One checkerboard pass: the pixels of colour pass.color.
  void (*update)(const impl::FrameView& f, const impl::PassParams& pass, cudaStream_t stream);
  void (*restore_details)(const impl::FrameView& f, const impl::Plane* upsampled,
                          const float* costs, float margin, cudaStream_t stream);
  void (*support_points)(const impl::FrameView& f, int cell, float threshold, int cells_x,
                         int cells_y, impl::SupportPoint* points, uint8_t* found,
                         cudaStream_t stream);
  // Pixels whose cost is >= threshold restart from `priors` (the planar priors or the seeds).
  void (*adopt_priors)(const impl::FrameView& f, const impl::Plane* priors, float threshold,
                       uint8_t* adopted, cudaStream_t stream);
  void (*depth_of_planes)(const impl::Plane* planes, float* depth, int n, cudaStream_t stream);
  // impl::ConsistentViews of every pixel into out (one byte per pixel).
  void (*consistent_views)(const impl::FrameView& f, float max_reprojection,
                           float max_relative_depth, uint8_t* out, cudaStream_t stream);
};

// Texture-unit interpolation, fused multiply-adds and the hardware's fast exp/log: the production
// kernels.
const KernelSet& DefaultKernels();
// Bit-identical to the CPU backend (software interpolation, no fused multiply-add), about 3x
// slower.
const KernelSet& ExactKernels();

}  // namespace urbanmvs::mvs::internal::kernels
