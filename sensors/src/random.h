// Reproducible random draws for the seed-quality controls: uniform, Gaussian and index draws of our
// own over std::mt19937_64 (whose output the C++ standard fixes, unlike that of the std::
// distributions), so a study gives the same seeds on every platform and standard library.
#pragma once

#include <cstdint>
#include <random>

namespace urbanmvs::sensors::internal {

class Random {
 public:
  // One independent stream per (seed, stream) pair, e.g. (options.seed, frame).
  Random(uint64_t seed, uint64_t stream);

  // Uniform in [0, 1) with 53 random bits.
  double Uniform();
  // Standard normal (Box-Muller).
  double Gaussian();
  // Uniform integer in [0, n), n > 0, without modulo bias.
  uint64_t Below(uint64_t n);

 private:
  std::mt19937_64 engine_;
  bool has_spare_ = false;
  double spare_ = 0;
};

}  // namespace urbanmvs::sensors::internal
