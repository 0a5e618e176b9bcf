// CreateCudaSolver() of a build without CUDA: the CUDA backend was asked for but cannot exist here.
#include "solver.h"
#include "urbanmvs/gpu/device.h"

namespace urbanmvs::refine::internal {

std::unique_ptr<Solver> CreateCudaSolver() {
  gpu::RequireCudaDevice();  // throws "built without CUDA"
  return nullptr;
}

}  // namespace urbanmvs::refine::internal
