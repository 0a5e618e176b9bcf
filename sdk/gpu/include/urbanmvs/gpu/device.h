// What the GPU side of this build can do, without exposing CUDA types. A build without CUDA (or a
// machine without a GPU) answers "none"; stages that are asked for the CUDA backend call
// RequireCudaDevice(), which throws UnsupportedError saying why ("built without CUDA", "no CUDA
// device: <driver message>").
#pragma once

#include <string>

namespace urbanmvs::gpu {

// True if this library was compiled with the CUDA backend.
bool BuiltWithCuda();
// Number of usable CUDA devices (0 without CUDA, without a driver or without a GPU).
int DeviceCount();
// "NVIDIA H100 80GB HBM3 (sm_90, 132 SMs, 79.1 GiB)", or why there is none.
std::string DeviceDescription(int device = 0);
// Throws UnsupportedError unless DeviceCount() > 0.
void RequireCudaDevice();

}  // namespace urbanmvs::gpu
