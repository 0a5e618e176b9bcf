#include "urbanmvs/mvs/patch_match_options.h"

#include <cmath>

#include "urbanmvs/core/options.h"

namespace urbanmvs::mvs {

const char* ToString(Backend backend) {
  switch (backend) {
    case Backend::kCpu:
      return "cpu";
    case Backend::kCuda:
      return "cuda";
  }
  return "unknown";
}

bool FromString(const std::string& text, Backend* backend) {
  if (text == "cpu") {
    *backend = Backend::kCpu;
  } else if (text == "cuda" || text == "gpu") {
    *backend = Backend::kCuda;
  } else {
    return false;
  }
  return true;
}

bool PatchMatchOptions::Check(std::string* error) const {
  URBANMVS_CHECK_OPTION_GE(num_sources, 1);
  URBANMVS_CHECK_OPTION_LE(num_sources, 8);
  URBANMVS_CHECK_OPTION(max_source_offset >= 1 && max_source_offset <= 1000, max_source_offset,
                        "must be in [1, 1000]");
  URBANMVS_CHECK_OPTION(std::isfinite(min_baseline) && min_baseline >= 0.0, min_baseline,
                        "must be finite and >= 0");
  URBANMVS_CHECK_OPTION(std::isfinite(min_depth) && min_depth > 0.0, min_depth,
                        "must be finite and > 0");
  URBANMVS_CHECK_OPTION(std::isfinite(max_depth) && max_depth > min_depth, max_depth,
                        "must be finite and > min_depth");
  URBANMVS_CHECK_OPTION_GE(num_scales, 1);
  URBANMVS_CHECK_OPTION_LE(num_scales, 6);
  // Upper bounds far beyond any useful schedule: a typo must not run for days.
  URBANMVS_CHECK_OPTION(num_photo_iterations >= 1 && num_photo_iterations <= 100,
                        num_photo_iterations, "must be in [1, 100]");
  URBANMVS_CHECK_OPTION(num_planar_iterations >= 0 && num_planar_iterations <= 100,
                        num_planar_iterations, "must be in [0, 100]");
  URBANMVS_CHECK_OPTION(num_geom_iterations >= 0 && num_geom_iterations <= 100, num_geom_iterations,
                        "must be in [0, 100]");
  URBANMVS_CHECK_OPTION(geom_pass_iterations >= 1 && geom_pass_iterations <= 100,
                        geom_pass_iterations, "must be in [1, 100]");
  URBANMVS_CHECK_OPTION(std::isfinite(sigma_spatial) && sigma_spatial > 0.f, sigma_spatial,
                        "must be finite and > 0");
  URBANMVS_CHECK_OPTION(std::isfinite(sigma_color) && sigma_color > 0.f, sigma_color,
                        "must be finite and > 0");
  URBANMVS_CHECK_OPTION(good_threshold > 0.f && good_threshold < 2.f, good_threshold,
                        "must be in (0, 2)");
  URBANMVS_CHECK_OPTION(bad_threshold > good_threshold && bad_threshold <= 2.f, bad_threshold,
                        "must be in (good_threshold, 2]");
  URBANMVS_CHECK_OPTION(num_view_samples >= 1 && num_view_samples <= 1000, num_view_samples,
                        "must be in [1, 1000]");
  URBANMVS_CHECK_OPTION(perturbation > 0.f && perturbation < 1.f, perturbation,
                        "must be in (0, 1)");
  URBANMVS_CHECK_OPTION(support_cost_threshold > 0.f && support_cost_threshold < 2.f,
                        support_cost_threshold, "must be in (0, 2)");
  URBANMVS_CHECK_OPTION(support_cell_size >= 1 && support_cell_size <= 1000, support_cell_size,
                        "must be in [1, 1000]");
  URBANMVS_CHECK_OPTION(std::isfinite(prior_sigma_angle_deg) && prior_sigma_angle_deg > 0.f,
                        prior_sigma_angle_deg, "must be finite and > 0");
  URBANMVS_CHECK_OPTION(std::isfinite(lambda_rep) && lambda_rep >= 0.f, lambda_rep,
                        "must be finite and >= 0");
  URBANMVS_CHECK_OPTION(std::isfinite(tau) && tau > 0.f, tau, "must be finite and > 0");
  URBANMVS_CHECK_OPTION(std::isfinite(lambda_cons) && lambda_cons >= 0.f, lambda_cons,
                        "must be finite and >= 0");
  URBANMVS_CHECK_OPTION(std::isfinite(upsample_sigma_spatial) && upsample_sigma_spatial > 0.f,
                        upsample_sigma_spatial, "must be finite and > 0");
  URBANMVS_CHECK_OPTION(std::isfinite(upsample_sigma_range) && upsample_sigma_range > 0.f,
                        upsample_sigma_range, "must be finite and > 0");
  URBANMVS_CHECK_OPTION(upsample_radius >= 1 && upsample_radius <= 16, upsample_radius,
                        "must be in [1, 16]");
  URBANMVS_CHECK_OPTION(std::isfinite(detail_margin) && detail_margin >= 0.f, detail_margin,
                        "must be finite and >= 0");
  URBANMVS_CHECK_OPTION(
      std::isfinite(ground_height) && ground_height >= 0.0 && ground_height <= 100.0, ground_height,
      "must be 0 (off) or in (0, 100] metres");
  URBANMVS_CHECK_OPTION(std::isfinite(ground_floor_tolerance) && ground_floor_tolerance >= 0.0 &&
                            ground_floor_tolerance <= 100.0,
                        ground_floor_tolerance, "must be 0 (off) or in (0, 100] metres");
  URBANMVS_CHECK_OPTION(std::isfinite(seed_depth_noise) && seed_depth_noise >= 0.f,
                        seed_depth_noise, "must be finite and >= 0");
  URBANMVS_CHECK_OPTION(std::isfinite(seed_normal_noise_deg) && seed_normal_noise_deg >= 0.f,
                        seed_normal_noise_deg, "must be finite and >= 0");
  URBANMVS_CHECK_OPTION(std::isfinite(seed_prior_sigma) && seed_prior_sigma >= 0.f,
                        seed_prior_sigma, "must be finite and >= 0");
  URBANMVS_CHECK_OPTION(std::isfinite(seed_prior_weight) && seed_prior_weight > 0.f,
                        seed_prior_weight, "must be finite and > 0");
  URBANMVS_CHECK_OPTION(seed_fallback_cost >= 0.f && seed_fallback_cost <= 2.f, seed_fallback_cost,
                        "must be in [0, 2]");
  URBANMVS_CHECK_OPTION(seed_fallback_views >= 0 && seed_fallback_views <= num_sources,
                        seed_fallback_views, "must be in [0, num_sources]");
  URBANMVS_CHECK_OPTION(num_threads >= 0 && num_threads <= 1024, num_threads,
                        "must be in [0, 1024]");
  URBANMVS_CHECK_OPTION(gpu_streams >= 1 && gpu_streams <= 64, gpu_streams, "must be in [1, 64]");
  return true;
}

}  // namespace urbanmvs::mvs
