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

namespace {

// One blocking-sync event per thread, destroyed with the thread.
struct WaitEvent {
  cudaEvent_t event = nullptr;
  WaitEvent() {
    UMVS_CUDA_CHECK(
        cudaEventCreateWithFlags(&event, cudaEventBlockingSync | cudaEventDisableTiming));
  }
  ~WaitEvent() {
    if (event != nullptr) cudaEventDestroy(event);
  }
};

}  // namespace

void WaitFor(cudaStream_t stream) {
  thread_local WaitEvent wait;
  UMVS_CUDA_CHECK(cudaEventRecord(wait.event, stream));
  UMVS_CUDA_CHECK(cudaEventSynchronize(wait.event));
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
