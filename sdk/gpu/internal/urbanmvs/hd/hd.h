// Plain-C++ math shared by the CPU backends and the CUDA kernels (compiled by both g++ and nvcc).
// Everything here is inline, allocation-free and uses only float arithmetic, so that both backends
// compute the same thing.
#pragma once

#include <cmath>
#include <cstdint>

#if defined(__CUDACC__)
#define UMVS_HD __host__ __device__ __forceinline__
#else
#define UMVS_HD inline
#endif

namespace urbanmvs::hd {

struct Vec2f {
  float x, y;
};

struct Vec3f {
  float x, y, z;
};

UMVS_HD Vec3f operator+(Vec3f a, Vec3f b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
UMVS_HD Vec3f operator-(Vec3f a, Vec3f b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
UMVS_HD Vec3f operator*(float s, Vec3f a) { return {s * a.x, s * a.y, s * a.z}; }
UMVS_HD Vec3f operator-(Vec3f a) { return {-a.x, -a.y, -a.z}; }
UMVS_HD float Dot(Vec3f a, Vec3f b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
UMVS_HD Vec3f Cross(Vec3f a, Vec3f b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
UMVS_HD float Norm(Vec3f a) { return sqrtf(Dot(a, a)); }
UMVS_HD Vec3f Normalized(Vec3f a) {
  const float n = Norm(a);
  return n > 0.f ? (1.f / n) * a : Vec3f{0.f, 0.f, -1.f};
}

// Row-major 3x3 matrix.
struct Mat3f {
  float m[9];
};

UMVS_HD Vec3f operator*(const Mat3f& a, Vec3f v) {
  return {a.m[0] * v.x + a.m[1] * v.y + a.m[2] * v.z, a.m[3] * v.x + a.m[4] * v.y + a.m[5] * v.z,
          a.m[6] * v.x + a.m[7] * v.y + a.m[8] * v.z};
}
UMVS_HD Mat3f operator*(const Mat3f& a, const Mat3f& b) {
  Mat3f c;
  for (int r = 0; r < 3; ++r) {
    for (int k = 0; k < 3; ++k) {
      c.m[3 * r + k] =
          a.m[3 * r] * b.m[k] + a.m[3 * r + 1] * b.m[3 + k] + a.m[3 * r + 2] * b.m[6 + k];
    }
  }
  return c;
}
UMVS_HD Vec3f TransposeTimes(const Mat3f& a, Vec3f v) {
  return {a.m[0] * v.x + a.m[3] * v.y + a.m[6] * v.z, a.m[1] * v.x + a.m[4] * v.y + a.m[7] * v.z,
          a.m[2] * v.x + a.m[5] * v.y + a.m[8] * v.z};
}

// Pinhole intrinsics (pixel centres at integer coordinates).
struct Intrinsics {
  float fx, fy, cx, cy;
  int width, height;
};

// Ray through pixel (u, v) with z = 1.
UMVS_HD Vec3f PixelRay(const Intrinsics& k, float u, float v) {
  return {(u - k.cx) / k.fx, (v - k.cy) / k.fy, 1.f};
}
UMVS_HD Vec2f ProjectPoint(const Intrinsics& k, Vec3f p) {
  return {k.fx * p.x / p.z + k.cx, k.fy * p.y / p.z + k.cy};
}
UMVS_HD bool InImage(const Intrinsics& k, float u, float v) {
  return u >= 0.f && v >= 0.f && u <= k.width - 1.f && v <= k.height - 1.f;
}

// Rigid transform X_b = R X_a + t.
struct Rigid {
  Mat3f R;
  Vec3f t;
};

UMVS_HD Vec3f Apply(const Rigid& T, Vec3f p) { return T.R * p + T.t; }
UMVS_HD Vec3f ApplyInverse(const Rigid& T, Vec3f p) { return TransposeTimes(T.R, p - T.t); }

constexpr float kPi = 3.14159265358979f;

}  // namespace urbanmvs::hd
