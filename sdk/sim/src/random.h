// Counter-based randomness of the generator. Every random number is a hash of (seed, stream,
// counters), never the state of a sequential generator shared between pixels, so results do not
// depend on the number of threads or the order of evaluation, and are the same on every platform
// (no std:: distributions, whose output is implementation-defined).
#pragma once

#include <cmath>
#include <cstdint>

namespace urbanmvs::sim::internal {

// SplitMix64's finalizer: a bijective 64-bit mixer with good avalanche.
inline uint64_t Mix64(uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

inline uint64_t Hash(uint64_t a, uint64_t b) { return Mix64(a ^ Mix64(b)); }
inline uint64_t Hash(uint64_t a, uint64_t b, uint64_t c) { return Hash(Hash(a, b), c); }
inline uint64_t Hash(uint64_t a, uint64_t b, uint64_t c, uint64_t d) {
  return Hash(Hash(a, b, c), d);
}

// Uniform in [0, 1) with 53 random bits.
inline double ToUnit(uint64_t h) {
  return static_cast<double>(h >> 11) * (1.0 / 9007199254740992.0);
}

// Standard normal from two hashed uniforms (Box-Muller).
inline double GaussianFromHash(uint64_t h) {
  const double u1 = 1.0 - ToUnit(h);  // (0, 1]
  const double u2 = ToUnit(Mix64(h ^ 0x5851f42d4c957f2dULL));
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
}

// Standard normal truncated to [-limit, limit] by redrawing (deterministic: the k-th redraw hashes
// k).
inline double TruncatedGaussianFromHash(uint64_t h, double limit) {
  for (uint64_t k = 0; k < 64; ++k) {
    const double g = GaussianFromHash(Hash(h, k));
    if (std::abs(g) <= limit) return g;
  }
  return 0.0;
}

// A small sequential generator for the scene layout (single-threaded, order is part of the
// definition).
class Rng {
 public:
  explicit Rng(uint64_t seed) : state_(Mix64(seed ^ 0x2545f4914f6cdd1dULL)) {}
  uint64_t Next() {
    state_ += 0x9e3779b97f4a7c15ULL;
    return Mix64(state_);
  }
  double Uniform() { return ToUnit(Next()); }
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform(); }
  bool Bernoulli(double p) { return Uniform() < p; }
  // Integer in [0, n).
  int Index(int n) { return static_cast<int>(Uniform() * n); }

 private:
  uint64_t state_;
};

}  // namespace urbanmvs::sim::internal
