// Reading 8-bit grey images from the per-pixel code. On the CPU: software bilinear interpolation with
// clamp-to-edge; in CUDA kernels: the texture unit (cudaFilterModeLinear, clamp, normalized-float read), whose
// 8-bit interpolation weights are the only difference between the backends. Intensities are returned in
// 0..255 as floats.
#pragma once

#include "urbanmvs/hd/hd.h"

#if defined(__CUDACC__)
#include <cuda_runtime.h>
#endif

namespace urbanmvs::mvs::impl {

struct ImageSampler {
  const uint8_t* data = nullptr;  // row-major, `pitch` bytes per row (host or device memory)
  int width = 0;
  int height = 0;
  int pitch = 0;
  unsigned long long texture = 0;  // cudaTextureObject_t over the same memory on the device (CPU: 0)

  UMVS_HD float At(int x, int y) const {
    x = x < 0 ? 0 : (x >= width ? width - 1 : x);
    y = y < 0 ? 0 : (y >= height ? height - 1 : y);
#if defined(__CUDA_ARCH__)
    return static_cast<float>(__ldg(data + y * pitch + x));
#else
    return static_cast<float>(data[y * pitch + x]);
#endif
  }

  UMVS_HD float Bilinear(float u, float v) const {
#if defined(__CUDA_ARCH__)
    return tex2D<float>(static_cast<cudaTextureObject_t>(texture), u + 0.5f, v + 0.5f) * 255.f;
#else
    const float fu = floorf(u), fv = floorf(v);
    const int x0 = static_cast<int>(fu), y0 = static_cast<int>(fv);
    const float a = u - fu, b = v - fv;
    const float p00 = At(x0, y0), p10 = At(x0 + 1, y0), p01 = At(x0, y0 + 1),
                p11 = At(x0 + 1, y0 + 1);
    return (1.f - b) * ((1.f - a) * p00 + a * p10) + b * ((1.f - a) * p01 + a * p11);
#endif
  }
};

}  // namespace urbanmvs::mvs::impl
