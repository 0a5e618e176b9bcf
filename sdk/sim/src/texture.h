// Procedural texture building blocks, all filtered for a footprint `fp` (metres covered by one
// sample): detail finer than the footprint is faded to its mean instead of aliasing, and hard edges
// are box-filtered analytically. This keeps a surface's appearance nearly the same from near and
// far views.
#pragma once

#include <cstdint>

#include <Eigen/Core>

namespace urbanmvs::sim::internal {

// Weight of a detail of wavelength `wavelength` seen with footprint fp: 1 when it spans >= 4
// footprints, 0 when <= 2, linear between.
inline double DetailWeight(double wavelength, double fp) {
  const double r = wavelength / fp;
  return r >= 4.0 ? 1.0 : (r <= 2.0 ? 0.0 : 0.5 * (r - 2.0));
}

// Value noise in [-1, 1] on the integer lattice, C2-smooth (quintic interpolation).
double ValueNoise(double x, double y, uint64_t seed);

// Fractal sum of `octaves` value-noise octaves, the first of wavelength `wavelength` metres, each
// next one half as long with amplitude * gain; octaves too fine for fp are faded out. Result in
// about [-1, 1], mean 0.
double Fbm(const Eigen::Vector2d& p, double wavelength, int octaves, double gain, double fp,
           uint64_t seed);

// Fraction of [x - fp / 2, x + fp / 2] covered by the pulses [k * period, k * period + width), k
// integer.
double PulseTrain(double x, double period, double width, double fp);

// Fraction of [x - fp / 2, x + fp / 2] inside [lo, hi].
double Interval(double x, double lo, double hi, double fp);

// Colour with BT.601 luma 1 from any RGB direction (tints multiply a grey level).
Eigen::Vector3f Tint(float r, float g, float b);

}  // namespace urbanmvs::sim::internal
