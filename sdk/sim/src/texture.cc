#include "texture.h"

#include <algorithm>
#include <cmath>

#include "random.h"

namespace urbanmvs::sim::internal {
namespace {

// A cheap 32-bit integer hash of a lattice point (the innermost loop of every texture):
// multiply-xorshift rounds, good enough for noise and the same on every platform.
inline double LatticeValue(int64_t ix, int64_t iy, uint32_t seed) {
  uint32_t h = seed ^ (static_cast<uint32_t>(ix) * 0x27d4eb2dU);
  h ^= static_cast<uint32_t>(iy) * 0x165667b1U;
  h = (h ^ (h >> 15)) * 0x2c1b3c6dU;
  h = (h ^ (h >> 12)) * 0x297a2d39U;
  h ^= h >> 15;
  return static_cast<double>(h) * (2.0 / 4294967296.0) - 1.0;
}

// floor() without a libm call (x86-64 without SSE4.1 has no rounding instruction); |x| < 2^62.
inline double FastFloor(double x) {
  const double t = static_cast<double>(static_cast<int64_t>(x));
  return t > x ? t - 1.0 : t;
}

inline double Quintic(double t) { return t * t * t * (t * (t * 6.0 - 15.0) + 10.0); }

// Antiderivative of the pulse train: the covered length in [0, x].
inline double PulseIntegral(double x, double period, double width) {
  const double k = FastFloor(x / period);
  return k * width + std::min(x - k * period, width);
}

}  // namespace

double ValueNoise(double x, double y, uint64_t seed) {
  const double fx = FastFloor(x), fy = FastFloor(y);
  const int64_t ix = static_cast<int64_t>(fx), iy = static_cast<int64_t>(fy);
  const double tx = Quintic(x - fx), ty = Quintic(y - fy);
  const uint32_t s = static_cast<uint32_t>(Mix64(seed));
  const double v00 = LatticeValue(ix, iy, s), v10 = LatticeValue(ix + 1, iy, s);
  const double v01 = LatticeValue(ix, iy + 1, s), v11 = LatticeValue(ix + 1, iy + 1, s);
  const double a = v00 + (v10 - v00) * tx;
  const double b = v01 + (v11 - v01) * tx;
  return a + (b - a) * ty;
}

double Fbm(const Eigen::Vector2d& p, double wavelength, int octaves, double gain, double fp,
           uint64_t seed) {
  double sum = 0, norm = 0, amplitude = 1;
  bool active = true;  // octaves only get finer: once one is faded out, so are all that follow
  for (int o = 0; o < octaves; ++o) {
    norm += amplitude;
    if (active) {
      const double w = DetailWeight(wavelength, fp);
      if (w > 0) {
        // A per-octave offset decorrelates the lattices of the octaves.
        const double s = 1.0 / wavelength;
        sum += w * amplitude * ValueNoise(p.x() * s + 17.31 * o, p.y() * s - 5.77 * o, seed + o);
      } else {
        active = false;
      }
    }
    amplitude *= gain;
    wavelength *= 0.5;
  }
  return norm > 0 ? sum / norm : 0.0;
}

double PulseTrain(double x, double period, double width, double fp) {
  if (fp < 1e-9) {
    const double f = x - FastFloor(x / period) * period;
    return f < width ? 1.0 : 0.0;
  }
  const double covered =
      PulseIntegral(x + 0.5 * fp, period, width) - PulseIntegral(x - 0.5 * fp, period, width);
  return std::clamp(covered / fp, 0.0, 1.0);
}

double Interval(double x, double lo, double hi, double fp) {
  if (fp < 1e-9) return (x >= lo && x <= hi) ? 1.0 : 0.0;
  const double a = std::max(lo, x - 0.5 * fp), b = std::min(hi, x + 0.5 * fp);
  return b > a ? (b - a) / fp : 0.0;
}

Eigen::Vector3f Tint(float r, float g, float b) {
  const float luma = 0.299f * r + 0.587f * g + 0.114f * b;
  return Eigen::Vector3f(r, g, b) / luma;
}

}  // namespace urbanmvs::sim::internal
