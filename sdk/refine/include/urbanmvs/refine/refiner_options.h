// Options of the confidence-based global refiner (the paper's `Ref` stage: Rossi et al., CVPR 2020,
// "Joint Graph-based Depth Refinement and Normal Estimation"; ../shared/reference/ALGORITHM.md,
// "Contribution 3"). Defaults are the reference values (lambda 7.5, gamma 5.5, 9x9 search window,
// 20 neighbours, 3x3 patches, sigma_int 0.07, sigma_spatial 3). The YAML section `refine:` mirrors
// this struct key for key.
#pragma once

#include <string>

#include "urbanmvs/mvs/patch_match_options.h"

namespace urbanmvs::refine {

struct RefinerOptions {
  // cpu: threads (the reference the tests trust); cuda: the GPU (needs a CUDA build and a device).
  mvs::Backend backend = mvs::Backend::kCpu;

  // --- Energy ----------------------------------------------------------------------------------
  // E = (1/N) sum_i c_i |rho_i - rho_hat_i| + (lambda/N) [ sum_i ||(w_ij r_ij)_j||_2
  //     + gamma sum_ij w_ij ||g_i - g_j||_2 ],  r_ij = rho_i - rho_j - <g_i, x_i - x_j>.
  float lambda = 7.5f;  // weight of the graph regulariser against the data term, > 0
  float gamma = 5.5f;   // weight of the plane-gradient differences inside the regulariser, >= 0

  // --- Graph (built once per call from the level's grey image) -----------------------------------
  int window_size = 9;     // pixels: neighbours are searched in a window of this size, odd, 3..11
  int patch_size = 3;      // pixels: patch compared between two pixels, odd, 1..7
  int max_neighbors = 20;  // the strongest edges kept per pixel, 1..32
  float sigma_intensity = 0.07f;  // patch similarity, on intensities in [0, 1], > 0
  float sigma_spatial = 3.f;      // pixels, spatial fall-off of the weights, > 0
  // Before normalization the strongest edge of a pixel has weight 1 and every other edge
  // exp(log-weight - 1), log-weight = -SSD / (2 sigma_int^2) - distance^2 / (2 sigma_spatial^2);
  // edges below this weight are dropped, so a pixel unlike all its neighbours keeps only its most
  // similar one (graph_impl.h: BuildEdges). In [0, 1).
  float min_relative_weight = 1e-4f;

  // --- Solver (diagonally preconditioned primal-dual; see graph_refiner.h) -----------------------
  int num_iterations = 60;  // primal-dual iterations per call, >= 1
  // Primal step multiplier at the first and at the last iteration (geometric in between; the dual
  // steps are divided by it), in units of the pixel's inverse depth: large steps first remove the
  // outliers, small steps last settle the oscillation around the non-smooth optimum.
  // step_first > 0, step_last in (0, step_first].
  float step_first = 1.f;
  float step_last = 0.002f;
  // Step scale of the plane gradient relative to the inverse depth, > 0.
  float gradient_step_scale = 0.01f;

  // --- Execution -------------------------------------------------------------------------------
  int num_threads = 0;  // CPU backend threads; 0 = all cores
  // Evaluate the energy before and after the solve (RefineReport); costs two passes.
  bool report_energy = false;

  bool Check(std::string* error) const;
};

template <typename Visitor>
void VisitFields(RefinerOptions& o, Visitor& v) {
  v("backend", o.backend);
  v("lambda", o.lambda);
  v("gamma", o.gamma);
  v("window_size", o.window_size);
  v("patch_size", o.patch_size);
  v("max_neighbors", o.max_neighbors);
  v("sigma_intensity", o.sigma_intensity);
  v("sigma_spatial", o.sigma_spatial);
  v("min_relative_weight", o.min_relative_weight);
  v("num_iterations", o.num_iterations);
  v("step_first", o.step_first);
  v("step_last", o.step_last);
  v("gradient_step_scale", o.gradient_step_scale);
  v("num_threads", o.num_threads);
  v("report_energy", o.report_energy);
}

}  // namespace urbanmvs::refine
