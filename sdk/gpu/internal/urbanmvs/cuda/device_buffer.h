// RAII device memory. A DeviceBuffer owns a stream-ordered allocation from UrbanMVS's memory pool
// (context.h: it caches freed blocks, so per-frame buffers cost no driver round trip); it cannot be
// copied, only moved. Kernels receive raw pointers (views) and never own memory.
#pragma once

#include <cuda_runtime.h>

#include <cstddef>
#include <utility>
#include <vector>

#include "urbanmvs/cuda/check.h"
#include "urbanmvs/cuda/context.h"

namespace urbanmvs::cuda {

template <typename T>
class DeviceBuffer {
 public:
  DeviceBuffer() = default;
  DeviceBuffer(size_t count, cudaStream_t stream) : count_(count), stream_(stream) {
    if (count_ > 0) {
      UMVS_CUDA_CHECK(cudaMallocFromPoolAsync(reinterpret_cast<void**>(&data_), count_ * sizeof(T),
                                              MemoryPool(), stream_));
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
    UMVS_CUDA_CHECK(
        cudaMemcpyAsync(data_, host, count * sizeof(T), cudaMemcpyHostToDevice, stream));
  }
  void Download(T* host, size_t count, cudaStream_t stream) const {
    UMVS_CUDA_CHECK(
        cudaMemcpyAsync(host, data_, count * sizeof(T), cudaMemcpyDeviceToHost, stream));
  }
  void CopyFrom(const DeviceBuffer& other, cudaStream_t stream) {
    UMVS_CUDA_CHECK(
        cudaMemcpyAsync(data_, other.data_, count_ * sizeof(T), cudaMemcpyDeviceToDevice, stream));
  }

 private:
  void Release() noexcept {
    // Freed on the stream it was allocated on: work queued there before the free completes first.
    // The owners synchronize other streams that used the buffer before dropping it.
    if (data_ != nullptr) cudaFreeAsync(data_, stream_);
    data_ = nullptr;
    count_ = 0;
  }

  T* data_ = nullptr;
  size_t count_ = 0;
  cudaStream_t stream_ = nullptr;
};

// A pitched 8-bit image on the device with a texture object over the same memory (bilinear
// filtering, clamp-to-edge, normalized-float reads: tex2D returns value / 255).
class DeviceImageU8 {
 public:
  DeviceImageU8() = default;
  DeviceImageU8(const uint8_t* host, int width, int height, cudaStream_t stream)
      : width_(width), height_(height) {
    UMVS_CUDA_CHECK(cudaMallocPitch(reinterpret_cast<void**>(&data_), &pitch_, width, height));
    UMVS_CUDA_CHECK(cudaMemcpy2DAsync(data_, pitch_, host, width, width, height,
                                      cudaMemcpyHostToDevice, stream));
    cudaResourceDesc res{};
    res.resType = cudaResourceTypePitch2D;
    res.res.pitch2D.devPtr = data_;
    res.res.pitch2D.desc = cudaCreateChannelDesc<unsigned char>();
    res.res.pitch2D.width = width;
    res.res.pitch2D.height = height;
    res.res.pitch2D.pitchInBytes = pitch_;
    cudaTextureDesc tex{};
    tex.addressMode[0] = cudaAddressModeClamp;
    tex.addressMode[1] = cudaAddressModeClamp;
    tex.filterMode = cudaFilterModeLinear;
    tex.readMode = cudaReadModeNormalizedFloat;
    tex.normalizedCoords = 0;
    UMVS_CUDA_CHECK(cudaCreateTextureObject(&texture_, &res, &tex, nullptr));
  }
  ~DeviceImageU8() { Release(); }
  DeviceImageU8(const DeviceImageU8&) = delete;
  DeviceImageU8& operator=(const DeviceImageU8&) = delete;
  DeviceImageU8(DeviceImageU8&& o) noexcept { *this = std::move(o); }
  DeviceImageU8& operator=(DeviceImageU8&& o) noexcept {
    if (this != &o) {
      Release();
      data_ = std::exchange(o.data_, nullptr);
      texture_ = std::exchange(o.texture_, 0);
      pitch_ = o.pitch_;
      width_ = o.width_;
      height_ = o.height_;
    }
    return *this;
  }

  const uint8_t* data() const { return data_; }
  size_t pitch() const { return pitch_; }
  cudaTextureObject_t texture() const { return texture_; }
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  void Release() noexcept {
    if (texture_ != 0) cudaDestroyTextureObject(texture_);
    if (data_ != nullptr) cudaFree(data_);
    texture_ = 0;
    data_ = nullptr;
  }

  uint8_t* data_ = nullptr;
  size_t pitch_ = 0;
  cudaTextureObject_t texture_ = 0;
  int width_ = 0;
  int height_ = 0;
};

}  // namespace urbanmvs::cuda
