#include "urbanmvs/mvs/patch_match_options.h"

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
  URBANMVS_CHECK_OPTION_GE(max_source_offset, 1);
  URBANMVS_CHECK_OPTION_GE(min_baseline, 0.0);
  URBANMVS_CHECK_OPTION_GT(min_depth, 0.0);
  URBANMVS_CHECK_OPTION(max_depth > min_depth, max_depth, "must be > min_depth");
  URBANMVS_CHECK_OPTION_GE(num_scales, 1);
  URBANMVS_CHECK_OPTION_LE(num_scales, 6);
  URBANMVS_CHECK_OPTION_GE(num_photo_iterations, 1);
  URBANMVS_CHECK_OPTION_GE(num_planar_iterations, 0);
  URBANMVS_CHECK_OPTION_GE(num_geom_iterations, 0);
  URBANMVS_CHECK_OPTION_GE(geom_pass_iterations, 1);
  URBANMVS_CHECK_OPTION_GT(sigma_spatial, 0.f);
  URBANMVS_CHECK_OPTION_GT(sigma_color, 0.f);
  URBANMVS_CHECK_OPTION(good_threshold > 0.f && good_threshold < 2.f, good_threshold,
                        "must be in (0, 2)");
  URBANMVS_CHECK_OPTION(bad_threshold > good_threshold && bad_threshold <= 2.f, bad_threshold,
                        "must be in (good_threshold, 2]");
  URBANMVS_CHECK_OPTION_GE(num_view_samples, 1);
  URBANMVS_CHECK_OPTION(perturbation > 0.f && perturbation < 1.f, perturbation,
                        "must be in (0, 1)");
  URBANMVS_CHECK_OPTION(support_cost_threshold > 0.f && support_cost_threshold < 2.f,
                        support_cost_threshold, "must be in (0, 2)");
  URBANMVS_CHECK_OPTION_GE(support_cell_size, 1);
  URBANMVS_CHECK_OPTION_GT(prior_sigma_angle_deg, 0.f);
  URBANMVS_CHECK_OPTION_GE(lambda_rep, 0.f);
  URBANMVS_CHECK_OPTION_GT(tau, 0.f);
  URBANMVS_CHECK_OPTION_GE(lambda_cons, 0.f);
  URBANMVS_CHECK_OPTION_GT(upsample_sigma_spatial, 0.f);
  URBANMVS_CHECK_OPTION_GT(upsample_sigma_range, 0.f);
  URBANMVS_CHECK_OPTION_GE(upsample_radius, 1);
  URBANMVS_CHECK_OPTION_GE(detail_margin, 0.f);
  URBANMVS_CHECK_OPTION_GE(seed_depth_noise, 0.f);
  URBANMVS_CHECK_OPTION_GE(seed_normal_noise_deg, 0.f);
  URBANMVS_CHECK_OPTION_GE(seed_prior_sigma, 0.f);
  URBANMVS_CHECK_OPTION_GT(seed_prior_weight, 0.f);
  URBANMVS_CHECK_OPTION(seed_fallback_cost >= 0.f && seed_fallback_cost <= 2.f, seed_fallback_cost,
                        "must be in [0, 2]");
  URBANMVS_CHECK_OPTION(seed_fallback_views >= 0 && seed_fallback_views <= num_sources,
                        seed_fallback_views, "must be in [0, num_sources]");
  URBANMVS_CHECK_OPTION_GE(num_threads, 0);
  URBANMVS_CHECK_OPTION_GE(gpu_streams, 1);
  return true;
}

}  // namespace urbanmvs::mvs
