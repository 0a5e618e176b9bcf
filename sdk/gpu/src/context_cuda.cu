#include <cstdint>

#include "urbanmvs/cuda/check.h"
#include "urbanmvs/cuda/context.h"
#include "urbanmvs/gpu/device.h"

namespace urbanmvs::cuda {

cudaMemPool_t MemoryPool() {
  static const cudaMemPool_t pool = [] {
    gpu::RequireCudaDevice();
    int device = 0;
    UMVS_CUDA_CHECK(cudaGetDevice(&device));
    cudaMemPoolProps props{};
    props.allocType = cudaMemAllocationTypePinned;
    props.location.type = cudaMemLocationTypeDevice;
    props.location.id = device;
    cudaMemPool_t p = nullptr;
    UMVS_CUDA_CHECK(cudaMemPoolCreate(&p, &props));
    uint64_t threshold = UINT64_MAX;
    UMVS_CUDA_CHECK(cudaMemPoolSetAttribute(p, cudaMemPoolAttrReleaseThreshold, &threshold));
    return p;
  }();
  return pool;
}

StreamSet::StreamSet(int count) : streams_(count > 0 ? count : 1, nullptr) {
  gpu::RequireCudaDevice();
  for (cudaStream_t& s : streams_)
    UMVS_CUDA_CHECK(cudaStreamCreateWithFlags(&s, cudaStreamNonBlocking));
}

StreamSet::~StreamSet() {
  cudaDeviceSynchronize();
  for (cudaStream_t s : streams_) {
    if (s != nullptr) cudaStreamDestroy(s);
  }
}

}  // namespace urbanmvs::cuda
