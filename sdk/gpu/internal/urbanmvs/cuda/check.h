// Checking every CUDA call and kernel launch: failures become exceptions naming the call, file and
// line, never an abort inside the library.
#pragma once

#include <cuda_runtime.h>

#include <stdexcept>
#include <string>

namespace urbanmvs::cuda {

class CudaError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline void Check(cudaError_t status, const char* expr, const char* file, int line) {
  if (status != cudaSuccess) {
    throw CudaError(std::string("CUDA error: ") + cudaGetErrorString(status) + " in " + expr +
                    " (" + file + ":" + std::to_string(line) + ")");
  }
}

}  // namespace urbanmvs::cuda

#define UMVS_CUDA_CHECK(expr) ::urbanmvs::cuda::Check((expr), #expr, __FILE__, __LINE__)
// After a kernel launch: launch-configuration errors now, execution errors at the next
// synchronization.
#define UMVS_CUDA_CHECK_LAUNCH() \
  ::urbanmvs::cuda::Check(cudaGetLastError(), "kernel launch", __FILE__, __LINE__)
