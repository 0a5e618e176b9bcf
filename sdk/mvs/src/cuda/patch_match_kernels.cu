// The PatchMatch kernels: one thread per pixel, each calling the shared per-pixel code of impl/.
// Thread blocks are 32 x 4; checkerboard passes map thread x to every other pixel of a row. The
// reference patch of each thread lives in shared memory in a strided layout (StridedRefPatch) to
// keep registers for the per-view costs. This file builds the default kernel set;
// patch_match_kernels_exact.cu builds it again with UMVS_EXACT_ARITHMETIC (and --fmad=false) as the
// set that is bit-identical to the CPU backend.
#ifndef UMVS_KERNEL_SET_NAME
#define UMVS_KERNEL_SET_NAME DefaultKernels
#endif

#include "cuda/patch_match_kernels.h"
#include "urbanmvs/cuda/check.h"

namespace urbanmvs::mvs::internal::kernels {
namespace {

constexpr int kBlockX = 32;
constexpr int kBlockY = 4;
constexpr int kThreads = kBlockX * kBlockY;
// Shared memory of the per-thread reference patches (StridedRefPatch): 2 * 36 floats per thread.
constexpr size_t kPatchSharedBytes = 2 * impl::kPatchSamples * kThreads * sizeof(float);

__device__ impl::StridedRefPatch ThreadPatch(float* shared) {
  const int t = threadIdx.y * blockDim.x + threadIdx.x;
  return impl::StridedRefPatch{shared + t, static_cast<int>(blockDim.x * blockDim.y), 0.f, 0.f};
}

template <int kViews>
__global__ void UpdateKernel(impl::FrameView f, impl::PassParams pass) {
  extern __shared__ float shared[];
  const int y = blockIdx.y * blockDim.y + threadIdx.y;
  const int x = 2 * (blockIdx.x * blockDim.x + threadIdx.x) + ((y + pass.color) & 1);
  if (x >= f.K0.width || y >= f.K0.height) return;
  impl::StridedRefPatch patch = ThreadPatch(shared);
  impl::UpdatePixel<kViews>(f, pass, x, y, patch);
}

template <int kViews>
__global__ void InitializeCostKernel(impl::FrameView f, const uint8_t* only) {
  extern __shared__ float shared[];
  const int x = blockIdx.x * blockDim.x + threadIdx.x;
  const int y = blockIdx.y * blockDim.y + threadIdx.y;
  if (x >= f.K0.width || y >= f.K0.height) return;
  if (only != nullptr && only[y * f.K0.width + x] == 0) return;
  impl::StridedRefPatch patch = ThreadPatch(shared);
  impl::InitializeCost<kViews>(f, x, y, patch);
}

__global__ void InitializeKernel(impl::FrameView f, impl::SeedView seeds, uint32_t step) {
  const int x = blockIdx.x * blockDim.x + threadIdx.x;
  const int y = blockIdx.y * blockDim.y + threadIdx.y;
  if (x >= f.K0.width || y >= f.K0.height) return;
  impl::InitializePixel(f, seeds, x, y, step);
}

__global__ void UpsampleKernel(impl::FrameView f, impl::UpsampleParams up) {
  const int x = blockIdx.x * blockDim.x + threadIdx.x;
  const int y = blockIdx.y * blockDim.y + threadIdx.y;
  if (x >= f.K0.width || y >= f.K0.height) return;
  f.planes[y * f.K0.width + x] = impl::UpsamplePixel(f, up, x, y);
}

__global__ void RestoreKernel(impl::FrameView f, const impl::Plane* upsampled, const float* costs,
                              float margin) {
  const int x = blockIdx.x * blockDim.x + threadIdx.x;
  const int y = blockIdx.y * blockDim.y + threadIdx.y;
  if (x >= f.K0.width || y >= f.K0.height) return;
  impl::RestoreDetail(f, upsampled, costs, margin, y * f.K0.width + x);
}

__global__ void SupportKernel(impl::FrameView f, int cell, float threshold, int cells_x,
                              int cells_y, impl::SupportPoint* points, uint8_t* found) {
  const int cx = blockIdx.x * blockDim.x + threadIdx.x;
  const int cy = blockIdx.y * blockDim.y + threadIdx.y;
  if (cx >= cells_x || cy >= cells_y) return;
  const int i = cy * cells_x + cx;
  found[i] = impl::CellSupportPoint(f, cx, cy, cell, threshold, &points[i]);
}

__global__ void AdoptPriorKernel(impl::FrameView f, const impl::Plane* priors, float threshold,
                                 uint8_t* adopted) {
  const int x = blockIdx.x * blockDim.x + threadIdx.x;
  const int y = blockIdx.y * blockDim.y + threadIdx.y;
  if (x >= f.K0.width || y >= f.K0.height) return;
  adopted[y * f.K0.width + x] = impl::AdoptPrior(f, priors, x, y, threshold);
}

__global__ void ConsistentViewsKernel(impl::FrameView f, float max_reprojection,
                                      float max_relative_depth, uint8_t* out) {
  const int x = blockIdx.x * blockDim.x + threadIdx.x;
  const int y = blockIdx.y * blockDim.y + threadIdx.y;
  if (x >= f.K0.width || y >= f.K0.height) return;
  out[y * f.K0.width + x] =
      static_cast<uint8_t>(impl::ConsistentViews(f, x, y, max_reprojection, max_relative_depth));
}

__global__ void DepthOfPlanesKernel(const impl::Plane* planes, float* depth, int n) {
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i < n) depth[i] = planes[i].depth;
}

dim3 PixelGrid(int width, int height) {
  return dim3((width + kBlockX - 1) / kBlockX, (height + kBlockY - 1) / kBlockY);
}

// The kernels are built for 4, 5 and 8 source views and a frame runs the smallest that holds its
// views: every view slot costs registers and a pass of each per-view loop even when unused, and 5
// is the four temporal sources with the stereo partner (configs/kitti.yaml on a stereo rig).
// The unused slots contribute nothing, so every instantiation gives the same result.
template <int kViews>
void ConfigureViews() {
  UMVS_CUDA_CHECK(cudaFuncSetAttribute(UpdateKernel<kViews>,
                                       cudaFuncAttributeMaxDynamicSharedMemorySize,
                                       static_cast<int>(kPatchSharedBytes)));
}

void Configure() {
  ConfigureViews<4>();
  ConfigureViews<5>();
  ConfigureViews<8>();
}

void Initialize(const impl::FrameView& f, const impl::SeedView& seeds, uint32_t step,
                cudaStream_t stream) {
  InitializeKernel<<<PixelGrid(f.K0.width, f.K0.height), dim3(kBlockX, kBlockY), 0, stream>>>(
      f, seeds, step);
  UMVS_CUDA_CHECK_LAUNCH();
}

void InitializeCost(const impl::FrameView& f, const uint8_t* only, cudaStream_t stream) {
  const dim3 grid = PixelGrid(f.K0.width, f.K0.height);
  if (f.num_sources <= 4) {
    InitializeCostKernel<4><<<grid, dim3(kBlockX, kBlockY), kPatchSharedBytes, stream>>>(f, only);
  } else if (f.num_sources <= 5) {
    InitializeCostKernel<5><<<grid, dim3(kBlockX, kBlockY), kPatchSharedBytes, stream>>>(f, only);
  } else {
    InitializeCostKernel<8><<<grid, dim3(kBlockX, kBlockY), kPatchSharedBytes, stream>>>(f, only);
  }
  UMVS_CUDA_CHECK_LAUNCH();
}

void Upsample(const impl::FrameView& f, const impl::UpsampleParams& up, cudaStream_t stream) {
  UpsampleKernel<<<PixelGrid(f.K0.width, f.K0.height), dim3(kBlockX, kBlockY), 0, stream>>>(f, up);
  UMVS_CUDA_CHECK_LAUNCH();
}

void Update(const impl::FrameView& f, const impl::PassParams& pass, cudaStream_t stream) {
  const dim3 grid(((f.K0.width + 1) / 2 + kBlockX - 1) / kBlockX,
                  (f.K0.height + kBlockY - 1) / kBlockY);
  if (f.num_sources <= 4) {
    UpdateKernel<4><<<grid, dim3(kBlockX, kBlockY), kPatchSharedBytes, stream>>>(f, pass);
  } else if (f.num_sources <= 5) {
    UpdateKernel<5><<<grid, dim3(kBlockX, kBlockY), kPatchSharedBytes, stream>>>(f, pass);
  } else {
    UpdateKernel<8><<<grid, dim3(kBlockX, kBlockY), kPatchSharedBytes, stream>>>(f, pass);
  }
  UMVS_CUDA_CHECK_LAUNCH();
}

void RestoreDetails(const impl::FrameView& f, const impl::Plane* upsampled, const float* costs,
                    float margin, cudaStream_t stream) {
  RestoreKernel<<<PixelGrid(f.K0.width, f.K0.height), dim3(kBlockX, kBlockY), 0, stream>>>(
      f, upsampled, costs, margin);
  UMVS_CUDA_CHECK_LAUNCH();
}

void SupportPoints(const impl::FrameView& f, int cell, float threshold, int cells_x, int cells_y,
                   impl::SupportPoint* points, uint8_t* found, cudaStream_t stream) {
  SupportKernel<<<PixelGrid(cells_x, cells_y), dim3(kBlockX, kBlockY), 0, stream>>>(
      f, cell, threshold, cells_x, cells_y, points, found);
  UMVS_CUDA_CHECK_LAUNCH();
}

void AdoptPriors(const impl::FrameView& f, const impl::Plane* priors, float threshold,
                 uint8_t* adopted, cudaStream_t stream) {
  AdoptPriorKernel<<<PixelGrid(f.K0.width, f.K0.height), dim3(kBlockX, kBlockY), 0, stream>>>(
      f, priors, threshold, adopted);
  UMVS_CUDA_CHECK_LAUNCH();
}

void DepthOfPlanes(const impl::Plane* planes, float* depth, int n, cudaStream_t stream) {
  DepthOfPlanesKernel<<<(n + 255) / 256, 256, 0, stream>>>(planes, depth, n);
  UMVS_CUDA_CHECK_LAUNCH();
}

void ConsistentViews(const impl::FrameView& f, float max_reprojection, float max_relative_depth,
                     uint8_t* out, cudaStream_t stream) {
  ConsistentViewsKernel<<<PixelGrid(f.K0.width, f.K0.height), dim3(kBlockX, kBlockY), 0, stream>>>(
      f, max_reprojection, max_relative_depth, out);
  UMVS_CUDA_CHECK_LAUNCH();
}

}  // namespace

const KernelSet& UMVS_KERNEL_SET_NAME() {
  static const KernelSet set = {Configure,     Initialize,     InitializeCost, Upsample,
                                Update,        RestoreDetails, SupportPoints,  AdoptPriors,
                                DepthOfPlanes, ConsistentViews};
  return set;
}

}  // namespace urbanmvs::mvs::internal::kernels
