// The smallest UrbanMVS program: render a synthetic street with exact ground truth, estimate the
// depth of its middle frame with PatchMatch on the CPU, and report the error.
//
//   street_depth [WIDTH HEIGHT]
#include <cstdio>
#include <cstdlib>

#include "urbanmvs/eval/depth_metrics.h"
#include "urbanmvs/mvs/patch_match.h"
#include "urbanmvs/sim/synthetic_street.h"

int main(int argc, char** argv) {
  urbanmvs::sim::SyntheticStreetOptions street_options;
  street_options.width = argc > 2 ? std::atoi(argv[1]) : 256;
  street_options.height = argc > 2 ? std::atoi(argv[2]) : 80;
  street_options.num_frames = 3;
  street_options.render_lidar = false;
  street_options.render_right = false;
  const urbanmvs::sim::SyntheticStreet street = urbanmvs::sim::GenerateStreet(street_options);

  urbanmvs::mvs::PatchMatchOptions options;  // the paper's parameters
  options.num_scales = 1;                    // a small image: one pyramid level is enough
  options.num_geom_iterations = 0;
  options.min_depth = 1.0;
  options.max_depth = 80.0;
  urbanmvs::mvs::PatchMatch patch_match(options);
  const std::vector<urbanmvs::DepthNormalMaps> maps = patch_match.Run(street.sequence);

  const urbanmvs::eval::DepthMetrics m =
      urbanmvs::eval::ComputeDepthMetrics(maps[1].depth, street.depth[1]);
  std::printf("frame 1 of the synthetic street (%dx%d): AbsRel %.3f, RMSE %.2f m, d<1.25 %.3f\n",
              street_options.width, street_options.height, m.abs_rel, m.rmse, m.delta1);
  return m.abs_rel < 0.5 ? 0 : 1;
}
