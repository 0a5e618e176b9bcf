// The confidence-based global refiner of the paper's `Ref` stage (../shared/reference/ALGORITHM.md,
// "Contribution 3"; Rossi, El Gheche, Kuhn, Frossard, "Joint Graph-based Depth Refinement and
// Normal Estimation", CVPR 2020), run by PatchMatch after each pyramid level through the
// mvs::LevelRefiner hook:
//
//   refine::GraphRefiner refiner(refiner_options);
//   patch_match.SetRefiner(&refiner);
//
// Variables, per pixel i: the inverse depth rho_i and the plane gradient g_i = (d rho/du, d rho/dv)
// of the pixel's tangent plane (inverse depth is affine on the image for a 3D plane). Energy over
// the N pixels, with r_ij = rho_i - rho_j - <g_i, x_i - x_j>:
//
//   E = (1/N) sum_i c_i |rho_i - rho_hat_i|
//     + (lambda/N) [ sum_i ||(w_ij r_ij)_j||_2 + gamma sum_ij w_ij ||g_i - g_j||_2 ]
//
// with rho_hat the input inverse depth, c_i = clip(1 - cost_i, 0, 1) (0 outside the depth range)
// and the graph: per pixel up to max_neighbors neighbours j in a window_size^2 window, weights from
// 3x3 patch similarity and distance, normalized to sum 1. The solution is kept in the inverse-depth
// box of the depth range. The output depth is 1 / rho and the normal follows from g: n ∝ -(fx gx,
// fy gy, rho - g^T (x - c)), so depth and normals are consistent by construction.
//
// Pixels without an estimate (depth 0 or not finite: masked, rejected) are not part of the graph
// and are returned unchanged. Pixels with confidence 0 (cost >= 1, or outside the depth range) are
// filled in by the regulariser from their neighbours. All-zero confidence is fine: the regulariser
// alone then smooths the input.
//
// Solver: diagonally preconditioned primal-dual (Chambolle & Pock 2011; Pock & Chambolle, ICCV
// 2011). The energy is convex but non-smooth (L1 data term, group-L2 and L2 graph terms, and the
// solution sits on their kinks: it is piecewise planar), which a primal-dual method handles
// directly through the proxes (a soft threshold and box clamp for the data term, projections onto
// unit balls for the graph terms). Each iteration is two data-parallel passes with no atomics and
// no global reductions: one over each pixel's out-edges (duals) and one over its in-edges (primal,
// through incoming-edge lists built with the graph once per call), so the CPU and the GPU run the
// same per-pixel code and agree to rounding. What makes it converge in tens of iterations instead
// of thousands:
//  - every dual row gets its own step 1 / (row sum); the residual group's prox becomes a projection
//    in a diagonal metric, solved exactly by a few Newton steps on the secular equation: 3x fewer
//    iterations than one step per group;
//  - each pixel's variables are scaled by its own inverse depth, so the steps follow the local
//    depth scale;
//  - the primal step multiplier decays geometrically from step_first to step_last over the
//    iterations (the dual steps inversely): large steps remove outliers early, small steps settle
//    the oscillation around the non-smooth optimum at the end;
//  - the iterations start from the confidence-weighted median (over each pixel's graph neighbours)
//    of the input inverse depth and plane gradient, which removes isolated outliers and random
//    normals up front (the energy being convex, the start only changes the speed).
// How close 60 iterations come to convergence: docs/BENCHMARKS.md, "Refiner".
// The alternatives are worse here: the reference code's Adam needs thousands of steps on this non-
// smooth energy, and IRLS + conjugate gradients needs nested iterations (a re-weighted system per
// outer step, each solved by many CG steps with two global dot products each) and only minimizes a
// smoothed energy. Storage: neighbour offsets as 4-bit dx/dy, weights and duals in binary16
// (identical on both backends).
#pragma once

#include <cstdint>
#include <memory>

#include "urbanmvs/mvs/level_refiner.h"
#include "urbanmvs/refine/refiner_options.h"

namespace urbanmvs::refine {

// What one call did. The counts and energies are filled when options.report_energy is on (on the
// GPU computing them waits for the stream); `computed` says whether they were.
struct RefineReport {
  bool computed = false;
  int width = 0, height = 0;
  int nodes = 0;      // pixels with an estimate (graph nodes)
  int64_t edges = 0;  // graph edges
  int iterations = 0;
  double initial_energy = 0;  // E at the input (rho = clipped rho_hat, g from the input normals)
  double final_energy = 0;    // E at the output
};

class GraphRefiner : public mvs::LevelRefiner {
 public:
  // Throws std::invalid_argument with Check()'s message on bad options, UnsupportedError if the
  // CUDA backend is asked for in a build without CUDA or on a machine without a GPU.
  explicit GraphRefiner(const RefinerOptions& options);
  ~GraphRefiner() override;
  GraphRefiner(const GraphRefiner&) = delete;
  GraphRefiner& operator=(const GraphRefiner&) = delete;

  // Host maps, on the configured backend (CUDA: uploaded, refined, downloaded). Throws InputError
  // naming the frame and level if the maps are inconsistent (missing maps, sizes, depth range).
  void Refine(mvs::LevelMaps& maps) override;
  // Device maps, refined in place on maps.stream without a host round trip; returns false (and does
  // nothing) when the backend is the CPU, so that the caller falls back to Refine().
  bool RefineOnDevice(const mvs::DeviceLevelMaps& maps) override;

  // The same, returning what the call did. Safe to call from several threads at once (each call
  // uses its own cached workspace).
  RefineReport RefineWithReport(mvs::LevelMaps& maps);
  bool RefineOnDeviceWithReport(const mvs::DeviceLevelMaps& maps, RefineReport* report);

  const RefinerOptions& options() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace urbanmvs::refine
