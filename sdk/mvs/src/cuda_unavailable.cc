// CreateCudaBackend() of a build without CUDA: the CUDA backend was asked for but cannot exist
// here.
#include "backend.h"
#include "urbanmvs/gpu/device.h"

namespace urbanmvs::mvs::internal {

std::unique_ptr<Backend> CreateCudaBackend(const PatchMatchOptions&) {
  gpu::RequireCudaDevice();  // throws "built without CUDA"
  return nullptr;
}

}  // namespace urbanmvs::mvs::internal
