// Seed-quality controls for studies of how the number and the quality of seeds change the result
// (the paper's "RMSE vs number of input depth values"): keep N samples, add depth noise, replace a
// fraction with gross outliers, drop image regions. They act on a provider's sparse samples before
// densification/triangulation, so a LiDAR provider with 300 kept points triangulates those 300
// points.
//
// Everything is reproducible: the same samples, options and frame give the same result on every
// platform (our own uniform, Gaussian and shuffle draws over std::mt19937_64, whose output the C++
// standard fixes; the std:: distributions are not specified bit for bit).
#pragma once

#include <cstdint>
#include <string>

#include "urbanmvs/core/camera.h"
#include "urbanmvs/core/seeds.h"

namespace urbanmvs::sensors {

struct SeedQualityOptions {
  // Keep at most this many samples per frame (a uniform random subset, after the region drop), -1 =
  // all;
  // >= -1.
  int max_samples = -1;
  // Gaussian depth noise added to every kept sample: sigma = depth_noise_m metres plus
  // depth_noise_percent percent of the depth (two independent draws). Both >= 0. Samples whose
  // depth ends up <= 0 are dropped.
  double depth_noise_m = 0.0;
  double depth_noise_percent = 0.0;
  // Fraction of the kept samples (exactly round(fraction * n), drawn at random) whose depth is
  // replaced by a gross outlier: multiplied or divided (equal odds) by a factor drawn log-uniformly
  // in [outlier_min_factor, outlier_max_factor]. Fraction in [0, 1]; 1 < min factor <= max factor.
  double outlier_fraction = 0.0;
  double outlier_min_factor = 1.25;
  double outlier_max_factor = 3.0;
  // Drop every sample inside the rectangle [drop_x_min, drop_x_max) x [drop_y_min, drop_y_max),
  // given as fractions of the image width and height, each in [0, 1]. The region is empty unless
  // min < max on both axes (the default). The lower half of the image: x 0..1, y 0.5..1.
  double drop_x_min = 0.0;
  double drop_x_max = 0.0;
  double drop_y_min = 0.0;
  double drop_y_max = 0.0;
  // Key of the random draws; each frame draws its own stream from (seed, frame).
  uint64_t seed = 0;

  // True if the options change nothing (all samples kept as they are).
  bool IsIdentity() const;
  bool Check(std::string* error) const;
};

template <class V>
void VisitFields(SeedQualityOptions& o, V& v) {
  v("max_samples", o.max_samples);
  v("depth_noise_m", o.depth_noise_m);
  v("depth_noise_percent", o.depth_noise_percent);
  v("outlier_fraction", o.outlier_fraction);
  v("outlier_min_factor", o.outlier_min_factor);
  v("outlier_max_factor", o.outlier_max_factor);
  v("drop_x_min", o.drop_x_min);
  v("drop_x_max", o.drop_x_max);
  v("drop_y_min", o.drop_y_min);
  v("drop_y_max", o.drop_y_max);
  v("seed", o.seed);
}

// What ApplySeedQuality did (for logs and tests).
struct SeedQualityStats {
  size_t num_input = 0;
  size_t num_dropped_region = 0;  // inside the drop rectangle
  size_t num_dropped_count = 0;   // beyond max_samples
  size_t num_outliers = 0;        // replaced by gross outliers
  size_t num_dropped_depth = 0;   // depth <= 0 or not finite after the noise
  size_t num_output = 0;
};

// Applies, in this order: the region drop, the max_samples subset, the depth noise, the outliers.
// `camera` gives the image size the region fractions refer to; `frame` selects the random stream.
// The order of the surviving samples is kept. Throws std::invalid_argument with Check()'s message
// on bad options.
SparseDepth ApplySeedQuality(const SparseDepth& samples, const PinholeCamera& camera,
                             const SeedQualityOptions& options, int frame,
                             SeedQualityStats* stats = nullptr);

}  // namespace urbanmvs::sensors
