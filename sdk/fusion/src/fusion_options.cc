#include "urbanmvs/fusion/fusion_options.h"

#include "urbanmvs/core/options.h"

namespace urbanmvs::fusion {

bool FusionOptions::Check(std::string* error) const {
  URBANMVS_CHECK_OPTION_GT(max_reprojection, 0.f);
  URBANMVS_CHECK_OPTION(max_relative_depth > 0.f && max_relative_depth < 1.f, max_relative_depth,
                        "must be in (0, 1)");
  URBANMVS_CHECK_OPTION(max_normal_angle_deg > 0.f && max_normal_angle_deg <= 180.f,
                        max_normal_angle_deg, "must be in (0, 180]");
  URBANMVS_CHECK_OPTION_GE(min_views, 1);
  URBANMVS_CHECK_OPTION_GE(window_radius, 1);
  URBANMVS_CHECK_OPTION_LE(window_radius, 8);
  URBANMVS_CHECK_OPTION(min_views <= 2 * window_radius, min_views,
                        "must be <= 2 * window_radius (the number of sources)");
  URBANMVS_CHECK_OPTION_GE(min_depth, 0.f);
  URBANMVS_CHECK_OPTION(max_depth == 0.f || max_depth > min_depth, max_depth,
                        "must be 0 (no limit) or > min_depth");
  URBANMVS_CHECK_OPTION(max_cost > 0.f && max_cost <= 2.f, max_cost, "must be in (0, 2]");
  URBANMVS_CHECK_OPTION_GE(num_threads, 0);
  return true;
}

}  // namespace urbanmvs::fusion
