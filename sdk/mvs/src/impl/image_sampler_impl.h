// Reading 8-bit grey images from the per-pixel code. Intensities are returned in 0..255 as floats.
// Bilinear interpolation: in software (clamp-to-edge) on the CPU and in the CUDA kernels built with
// UMVS_EXACT_ARITHMETIC (bit-identical to the CPU); through the texture unit (8-bit interpolation
// weights) in the default CUDA kernels, which is about 3x faster.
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
  unsigned long long texture = 0;  // cudaTextureObject_t over the same memory (device only; CPU: 0)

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
#if defined(__CUDA_ARCH__) && !defined(UMVS_EXACT_ARITHMETIC)
    return tex2D<float>(static_cast<cudaTextureObject_t>(texture), u + 0.5f, v + 0.5f) * 255.f;
#else
    const float fu = floorf(u), fv = floorf(v);
    const float a = u - fu, b = v - fv;
    // The bounds are tested on the floats: a huge or infinite coordinate would overflow the int
    // (and a NaN fails every comparison, so it takes the clamped path).
    if (fu >= 0.f && fv >= 0.f && fu < static_cast<float>(width - 1) &&
        fv < static_cast<float>(height - 1)) {
      const int x0 = static_cast<int>(fu), y0 = static_cast<int>(fv);
      // Inside: the four texels without clamping (same arithmetic as below).
      const uint8_t* r0 = data + y0 * pitch + x0;
      const uint8_t* r1 = r0 + pitch;
      const float p00 = Load(r0), p10 = Load(r0 + 1), p01 = Load(r1), p11 = Load(r1 + 1);
      return (1.f - b) * ((1.f - a) * p00 + a * p10) + b * ((1.f - a) * p01 + a * p11);
    }
    // Clamped to one texel beyond the border before the conversion, so that x0 + 1 cannot overflow.
    int x0 = static_cast<int>(fmaxf(-1.f, fminf(fu, static_cast<float>(width))));
    int y0 = static_cast<int>(fmaxf(-1.f, fminf(fv, static_cast<float>(height))));
    int x1 = x0 + 1, y1 = y0 + 1;
    x0 = x0 < 0 ? 0 : (x0 >= width ? width - 1 : x0);
    x1 = x1 < 0 ? 0 : (x1 >= width ? width - 1 : x1);
    y0 = y0 < 0 ? 0 : (y0 >= height ? height - 1 : y0);
    y1 = y1 < 0 ? 0 : (y1 >= height ? height - 1 : y1);
    const float p00 = Texel(x0, y0), p10 = Texel(x1, y0), p01 = Texel(x0, y1), p11 = Texel(x1, y1);
    return (1.f - b) * ((1.f - a) * p00 + a * p10) + b * ((1.f - a) * p01 + a * p11);
#endif
  }

 private:
  UMVS_HD float Texel(int x, int y) const { return Load(data + y * pitch + x); }
  UMVS_HD static float Load(const uint8_t* p) {
#if defined(__CUDA_ARCH__)
    return static_cast<float>(__ldg(p));
#else
    return static_cast<float>(*p);
#endif
  }
};

}  // namespace urbanmvs::mvs::impl
