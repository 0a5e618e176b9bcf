#include "urbanmvs/sensors/seed_quality.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <vector>

#include "random.h"
#include "urbanmvs/core/options.h"

namespace urbanmvs::sensors {

bool SeedQualityOptions::IsIdentity() const {
  const bool no_region = !(drop_x_min < drop_x_max && drop_y_min < drop_y_max);
  return max_samples < 0 && depth_noise_m == 0 && depth_noise_percent == 0 &&
         outlier_fraction == 0 && no_region;
}

bool SeedQualityOptions::Check(std::string* error) const {
  URBANMVS_CHECK_OPTION_GE(max_samples, -1);
  URBANMVS_CHECK_OPTION(std::isfinite(depth_noise_m) && depth_noise_m >= 0, depth_noise_m,
                        "must be finite and >= 0");
  URBANMVS_CHECK_OPTION(std::isfinite(depth_noise_percent) && depth_noise_percent >= 0,
                        depth_noise_percent, "must be finite and >= 0");
  URBANMVS_CHECK_OPTION(outlier_fraction >= 0 && outlier_fraction <= 1, outlier_fraction,
                        "must be in [0, 1]");
  URBANMVS_CHECK_OPTION_GT(outlier_min_factor, 1.0);
  URBANMVS_CHECK_OPTION(
      std::isfinite(outlier_max_factor) && outlier_max_factor >= outlier_min_factor,
      outlier_max_factor, "must be finite and >= outlier_min_factor");
  URBANMVS_CHECK_OPTION(drop_x_min >= 0 && drop_x_min <= 1, drop_x_min, "must be in [0, 1]");
  URBANMVS_CHECK_OPTION(drop_x_max >= 0 && drop_x_max <= 1, drop_x_max, "must be in [0, 1]");
  URBANMVS_CHECK_OPTION(drop_y_min >= 0 && drop_y_min <= 1, drop_y_min, "must be in [0, 1]");
  URBANMVS_CHECK_OPTION(drop_y_max >= 0 && drop_y_max <= 1, drop_y_max, "must be in [0, 1]");
  return true;
}

SparseDepth ApplySeedQuality(const SparseDepth& samples, const PinholeCamera& camera,
                             const SeedQualityOptions& options, int frame,
                             SeedQualityStats* stats) {
  if (std::string error; !options.Check(&error)) {
    throw std::invalid_argument("SeedQualityOptions: " + error);
  }
  SeedQualityStats s;
  s.num_input = samples.size();
  // Separate streams for the subset, the noise and the outliers: changing the noise level of a
  // study keeps the same subset of points.
  internal::Random subset_rng(options.seed, 4 * static_cast<uint64_t>(frame) + 0);
  internal::Random noise_rng(options.seed, 4 * static_cast<uint64_t>(frame) + 1);
  internal::Random outlier_rng(options.seed, 4 * static_cast<uint64_t>(frame) + 2);

  // 1. Region drop (pixel coordinates: the rectangle's fractions of the image extent [-0.5, size -
  // 0.5)).
  std::vector<size_t> kept;
  kept.reserve(samples.size());
  const bool region =
      options.drop_x_min < options.drop_x_max && options.drop_y_min < options.drop_y_max;
  for (size_t i = 0; i < samples.size(); ++i) {
    if (region) {
      const double fx = (samples[i].u + 0.5) / camera.width;
      const double fy = (samples[i].v + 0.5) / camera.height;
      if (fx >= options.drop_x_min && fx < options.drop_x_max && fy >= options.drop_y_min &&
          fy < options.drop_y_max) {
        ++s.num_dropped_region;
        continue;
      }
    }
    kept.push_back(i);
  }

  // 2. A uniform subset of max_samples (partial Fisher-Yates), back in input order.
  if (options.max_samples >= 0 && kept.size() > static_cast<size_t>(options.max_samples)) {
    const size_t n = static_cast<size_t>(options.max_samples);
    for (size_t i = 0; i < n; ++i) {
      const size_t j = i + static_cast<size_t>(subset_rng.Below(kept.size() - i));
      std::swap(kept[i], kept[j]);
    }
    s.num_dropped_count = kept.size() - n;
    kept.resize(n);
    std::sort(kept.begin(), kept.end());
  }

  SparseDepth out;
  out.reserve(kept.size());
  for (size_t i : kept) out.push_back(samples[i]);

  // 3. Depth noise.
  if (options.depth_noise_m > 0 || options.depth_noise_percent > 0) {
    for (DepthSample& d : out) {
      const double z = d.depth;
      const double noisy = z + options.depth_noise_m * noise_rng.Gaussian() +
                           0.01 * options.depth_noise_percent * z * noise_rng.Gaussian();
      d.depth = static_cast<float>(noisy);
    }
  }

  // 4. Gross outliers: exactly round(fraction * n) of the samples.
  if (options.outlier_fraction > 0 && !out.empty()) {
    const size_t n = out.size();
    const size_t num = static_cast<size_t>(std::llround(options.outlier_fraction * n));
    std::vector<size_t> order(n);
    std::iota(order.begin(), order.end(), size_t{0});
    const double log_min = std::log(options.outlier_min_factor);
    const double log_max = std::log(options.outlier_max_factor);
    for (size_t i = 0; i < num; ++i) {
      const size_t j = i + static_cast<size_t>(outlier_rng.Below(n - i));
      std::swap(order[i], order[j]);
      const double factor = std::exp(log_min + (log_max - log_min) * outlier_rng.Uniform());
      DepthSample& d = out[order[i]];
      d.depth =
          static_cast<float>(outlier_rng.Uniform() < 0.5 ? d.depth * factor : d.depth / factor);
    }
    s.num_outliers = num;
  }

  // Noise can push a depth to <= 0: such a sample is no depth at all.
  const size_t before = out.size();
  out.erase(
      std::remove_if(out.begin(), out.end(),
                     [](const DepthSample& d) { return !(std::isfinite(d.depth) && d.depth > 0); }),
      out.end());
  s.num_dropped_depth = before - out.size();
  s.num_output = out.size();
  if (stats != nullptr) *stats = s;
  return out;
}

}  // namespace urbanmvs::sensors
