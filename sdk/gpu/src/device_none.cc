// The GPU query of a build without CUDA.
#include "urbanmvs/core/error.h"
#include "urbanmvs/gpu/device.h"

namespace urbanmvs::gpu {

bool BuiltWithCuda() { return false; }
int DeviceCount() { return 0; }
std::string DeviceDescription(int) { return "none (built without CUDA)"; }
void RequireCudaDevice() {
  throw UnsupportedError("the CUDA backend was requested but UrbanMVS was built without CUDA");
}

}  // namespace urbanmvs::gpu
