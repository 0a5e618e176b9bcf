// The CUDA resources the backends share, one set per process: the memory pool of every
// DeviceBuffer and the streams the backends hold. The pool is UrbanMVS's own (on the current
// device, made on first use, never returned: buffers may outlive any owner), so the device's
// default pool, which other code of the process may use, keeps its settings.
#pragma once

#include <cuda_runtime.h>

#include <vector>

namespace urbanmvs::cuda {

// Keeps freed blocks (frames come and go with the same sizes, so per-frame buffers cost no driver
// round trip). Throws UnsupportedError without a device.
cudaMemPool_t MemoryPool();

// Waits until the work queued on `stream` is done, the calling thread asleep meanwhile (an event
// made with cudaEventBlockingSync, one per thread). cudaStreamSynchronize would spin: with one
// context on a many-core host, the runtime's default keeps every waiting thread busy, and the
// backends' stream workers spend most of their time waiting. The process's device flags stay
// as they are. Throws CudaError.
void WaitFor(cudaStream_t stream);

// Non-blocking streams on the current device, destroyed with the set (after the device is idle:
// the holder's work may still be queued on them).
class StreamSet {
 public:
  explicit StreamSet(int count);
  ~StreamSet();
  StreamSet(const StreamSet&) = delete;
  StreamSet& operator=(const StreamSet&) = delete;

  cudaStream_t operator[](size_t i) const { return streams_[i]; }
  size_t size() const { return streams_.size(); }

 private:
  std::vector<cudaStream_t> streams_;
};

}  // namespace urbanmvs::cuda
