#include "urbanmvs/refine/refiner_options.h"

#include "urbanmvs/core/options.h"

namespace urbanmvs::refine {

bool RefinerOptions::Check(std::string* error) const {
  URBANMVS_CHECK_OPTION_GT(lambda, 0.f);
  URBANMVS_CHECK_OPTION_GE(gamma, 0.f);
  URBANMVS_CHECK_OPTION(window_size >= 3 && window_size <= 11 && window_size % 2 == 1, window_size,
                        "must be odd, in [3, 11]");
  URBANMVS_CHECK_OPTION(patch_size >= 1 && patch_size <= 7 && patch_size % 2 == 1, patch_size,
                        "must be odd, in [1, 7]");
  URBANMVS_CHECK_OPTION_GE(max_neighbors, 1);
  URBANMVS_CHECK_OPTION_LE(max_neighbors, 32);
  URBANMVS_CHECK_OPTION_GT(sigma_intensity, 0.f);
  URBANMVS_CHECK_OPTION_GT(sigma_spatial, 0.f);
  URBANMVS_CHECK_OPTION(min_relative_weight >= 0.f && min_relative_weight < 1.f,
                        min_relative_weight, "must be in [0, 1)");
  URBANMVS_CHECK_OPTION_GE(num_iterations, 1);
  URBANMVS_CHECK_OPTION_GT(step_first, 0.f);
  URBANMVS_CHECK_OPTION(step_last > 0.f && step_last <= step_first, step_last,
                        "must be in (0, step_first]");
  URBANMVS_CHECK_OPTION_GT(gradient_step_scale, 0.f);
  URBANMVS_CHECK_OPTION_GE(num_threads, 0);
  return true;
}

}  // namespace urbanmvs::refine
