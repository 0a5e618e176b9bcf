// The GPU query of a CUDA build.
#include <cuda_runtime.h>

#include <cstdio>
#include <string>

#include "urbanmvs/core/error.h"
#include "urbanmvs/gpu/device.h"

namespace urbanmvs::gpu {

bool BuiltWithCuda() { return true; }

int DeviceCount() {
  int n = 0;
  if (cudaGetDeviceCount(&n) != cudaSuccess) {
    cudaGetLastError();  // clear the sticky "no device" error
    return 0;
  }
  return n;
}

std::string DeviceDescription(int device) {
  int n = 0;
  const cudaError_t e = cudaGetDeviceCount(&n);
  if (e != cudaSuccess) {
    cudaGetLastError();
    return std::string("none (") + cudaGetErrorString(e) + ")";
  }
  if (device < 0 || device >= n) return "none (no device " + std::to_string(device) + ")";
  cudaDeviceProp p{};
  cudaGetDeviceProperties(&p, device);
  char memory[32];
  std::snprintf(memory, sizeof(memory), "%.1f GiB", p.totalGlobalMem / double(1 << 30));
  return std::string(p.name) + " (sm_" + std::to_string(p.major) + std::to_string(p.minor) + ", " +
         std::to_string(p.multiProcessorCount) + " SMs, " + memory + ")";
}

void RequireCudaDevice() {
  int n = 0;
  const cudaError_t e = cudaGetDeviceCount(&n);
  if (e != cudaSuccess || n == 0) {
    cudaGetLastError();
    throw UnsupportedError(
        std::string("the CUDA backend was requested but no CUDA device is usable: ") +
        (e != cudaSuccess ? cudaGetErrorString(e) : "no device"));
  }
}

}  // namespace urbanmvs::gpu
