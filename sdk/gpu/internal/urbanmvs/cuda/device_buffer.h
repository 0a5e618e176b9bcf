// RAII device memory. A DeviceBuffer owns a stream-ordered allocation (cudaMallocAsync from the device's
// default memory pool, which caches freed blocks, so per-frame buffers cost no driver round trip); it cannot
// be copied, only moved. Kernels receive raw pointers (views) and never own memory.
#pragma once

#include <cuda_runtime.h>

#include <cstddef>
#include <utility>
#include <vector>

#include "urbanmvs/cuda/check.h"

namespace urbanmvs::cuda {

template <typename T>
class DeviceBuffer {
 public:
  DeviceBuffer() = default;
  DeviceBuffer(size_t count, cudaStream_t stream) : count_(count), stream_(stream) {
    if (count_ > 0) {
      UMVS_CUDA_CHECK(cudaMallocAsync(reinterpret_cast<void**>(&data_), count_ * sizeof(T), stream_));
    }
  }
  ~DeviceBuffer() { Release(); }
  DeviceBuffer(const DeviceBuffer&) = delete;
  DeviceBuffer& operator=(const DeviceBuffer&) = delete;
  DeviceBuffer(DeviceBuffer&& o) noexcept { *this = std::move(o); }
  DeviceBuffer& operator=(DeviceBuffer&& o) noexcept {
    if (this != &o) {
      Release();
      data_ = std::exchange(o.data_, nullptr);
      count_ = std::exchange(o.count_, 0);
      stream_ = o.stream_;
    }
    return *this;
  }

  T* data() { return data_; }
  const T* data() const { return data_; }
  size_t size() const { return count_; }
  bool empty() const { return count_ == 0; }

  void Upload(const T* host, size_t count, cudaStream_t stream) {
    UMVS_CUDA_CHECK(cudaMemcpyAsync(data_, host, count * sizeof(T), cudaMemcpyHostToDevice, stream));
  }
  void Download(T* host, size_t count, cudaStream_t stream) const {
    UMVS_CUDA_CHECK(cudaMemcpyAsync(host, data_, count * sizeof(T), cudaMemcpyDeviceToHost, stream));
  }
  void CopyFrom(const DeviceBuffer& other, cudaStream_t stream) {
    UMVS_CUDA_CHECK(cudaMemcpyAsync(data_, other.data_, count_ * sizeof(T), cudaMemcpyDeviceToDevice,
                                    stream));
  }

 private:
  void Release() noexcept {
    // Freed on the stream it was allocated on: work queued there before the free completes first. The
    // owners synchronize other streams that used the buffer before dropping it.
    if (data_ != nullptr) cudaFreeAsync(data_, stream_);
    data_ = nullptr;
    count_ = 0;
  }

  T* data_ = nullptr;
  size_t count_ = 0;
  cudaStream_t stream_ = nullptr;
};

// A pitched 8-bit image on the device (rows aligned for coalesced reads).
class DeviceImageU8 {
 public:
  DeviceImageU8() = default;
  DeviceImageU8(const uint8_t* host, int width, int height, cudaStream_t stream)
      : width_(width), height_(height) {
    UMVS_CUDA_CHECK(cudaMallocPitch(reinterpret_cast<void**>(&data_), &pitch_, width, height));
    UMVS_CUDA_CHECK(cudaMemcpy2DAsync(data_, pitch_, host, width, width, height,
                                      cudaMemcpyHostToDevice, stream));
  }
  ~DeviceImageU8() { Release(); }
  DeviceImageU8(const DeviceImageU8&) = delete;
  DeviceImageU8& operator=(const DeviceImageU8&) = delete;
  DeviceImageU8(DeviceImageU8&& o) noexcept { *this = std::move(o); }
  DeviceImageU8& operator=(DeviceImageU8&& o) noexcept {
    if (this != &o) {
      Release();
      data_ = std::exchange(o.data_, nullptr);
      pitch_ = o.pitch_;
      width_ = o.width_;
      height_ = o.height_;
    }
    return *this;
  }

  const uint8_t* data() const { return data_; }
  size_t pitch() const { return pitch_; }
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  void Release() noexcept {
    if (data_ != nullptr) cudaFree(data_);
    data_ = nullptr;
  }

  uint8_t* data_ = nullptr;
  size_t pitch_ = 0;
  int width_ = 0;
  int height_ = 0;
};

}  // namespace urbanmvs::cuda
