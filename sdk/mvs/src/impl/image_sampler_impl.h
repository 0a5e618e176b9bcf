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
  // The same pixels as floats, where the backend keeps them (the CPU, whose window loops gather
  // them; there is no vector gather of bytes).
  const float* values = nullptr;

  UMVS_HD float At(int x, int y) const {
    x = x < 0 ? 0 : (x >= width ? width - 1 : x);
    y = y < 0 ? 0 : (y >= height ? height - 1 : y);
#if defined(__CUDA_ARCH__)
    return static_cast<float>(__ldg(data + y * pitch + x));
#else
    return static_cast<float>(data[y * pitch + x]);
#endif
  }

  // The four texels around (u, v) and the weight of the far ones, clamped to the edge: the
  // coordinates are clamped to [-1, size] first (so that a huge or infinite one cannot overflow the
  // int, and a NaN takes the far edge), then every pixel takes the same branch-free path, which the
  // CPU's loops over a window vectorize.
  struct Footprint {
    int i00, i10, i01, i11;  // offsets of (x0, y0), (x1, y0), (x0, y1), (x1, y1) in `data`
    float a, b;              // weights of x1 and y1
  };
  UMVS_HD Footprint Locate(float u, float v) const {
    const float w = static_cast<float>(width), h = static_cast<float>(height);
    const float cu = ClampCoordinate(u, w), cv = ClampCoordinate(v, h);
    const float fu = floorf(cu), fv = floorf(cv);
    const int x0 = static_cast<int>(ClampTexel(fu, w)),
              x1 = static_cast<int>(ClampTexel(fu + 1.f, w));
    const int y0 = static_cast<int>(ClampTexel(fv, h)) * pitch;
    const int y1 = static_cast<int>(ClampTexel(fv + 1.f, h)) * pitch;
    return {y0 + x0, y0 + x1, y1 + x0, y1 + x1, cu - fu, cv - fv};
  }

  // The bilinear value at a footprint, read from `pixels`: the image's bytes or a float copy of
  // them with the same pitch.
  template <class Pixel>
  UMVS_HD static float Interpolate(const Pixel* pixels, const Footprint& t) {
    const float p00 = Load(pixels + t.i00), p10 = Load(pixels + t.i10);
    const float p01 = Load(pixels + t.i01), p11 = Load(pixels + t.i11);
    return (1.f - t.b) * ((1.f - t.a) * p00 + t.a * p10) + t.b * ((1.f - t.a) * p01 + t.a * p11);
  }

  UMVS_HD float Bilinear(float u, float v) const {
#if defined(__CUDA_ARCH__) && !defined(UMVS_EXACT_ARITHMETIC)
    return tex2D<float>(static_cast<cudaTextureObject_t>(texture), u + 0.5f, v + 0.5f) * 255.f;
#else
    return Interpolate(data, Locate(u, v));
#endif
  }

  UMVS_HD static float Load(const uint8_t* p) {
#if defined(__CUDA_ARCH__)
    return static_cast<float>(__ldg(p));
#else
    return static_cast<float>(*p);
#endif
  }
  UMVS_HD static float Load(const float* p) { return *p; }

 private:
  // Comparisons written as selects (not fminf / fmaxf), which vectorize.
  UMVS_HD static float ClampCoordinate(float c, float size) {
    c = c <= size ? c : size;
    return c >= -1.f ? c : -1.f;
  }
  UMVS_HD static float ClampTexel(float t, float size) {
    t = t <= size - 1.f ? t : size - 1.f;
    return t >= 0.f ? t : 0.f;
  }
};

}  // namespace urbanmvs::mvs::impl
