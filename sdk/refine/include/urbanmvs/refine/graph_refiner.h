// The confidence-based global refiner of the paper's `Ref` stage (ALGORITHM.md, "Contribution 3";
// Rossi, El Gheche, Kuhn, Frossard, "Joint Graph-based Depth Refinement and Normal Estimation",
// CVPR 2020), run by PatchMatch after each pyramid level through the mvs::LevelRefiner hook:
//
//   refine::GraphRefiner refiner(refiner_options);
//   patch_match.SetRefiner(&refiner);
//
// Variables, per pixel i: the inverse depth rho_i and the plane gradient g_i = (d rho / du, d rho /
// dv) of the pixel's tangent plane (inverse depth is affine on the image for a 3D plane). Energy, N
// pixels:
//
//   E = (1/N) sum_i c_i |rho_i - rho_hat_i|
//     + (lambda/N) [ sum_i || (w_ij (rho_i - rho_j - <g_i, x_i - x_j>))_j ||_2 + gamma sum_ij w_ij
//     ||g_i - g_j||_2 ]
//
// with rho_hat the input inverse depth, c_i = clip(1 - cost_i, 0, 1) (0 outside [min_depth,
// max_depth]), and the graph: per pixel up to max_neighbors neighbours j in a window_size^2 window,
// weights from 3x3 patch similarity and distance, normalized to sum 1. The solution is also kept in
// the inverse-depth box of the depth range. The output depth is 1 / rho and the normal follows from
// g: n ∝ -(fx gx, fy gy, rho - g^T (x - c)), so depth and normals are consistent by construction.
//
// Pixels without an estimate (depth 0 or not finite: masked, rejected) are not part of the graph
// and are returned unchanged. Pixels with confidence 0 (cost >= 1, or outside the depth range) are
// filled in by the regulariser from their neighbours. All-zero confidence is fine: the regulariser
// alone then smooths the input, starting from it.
//
// Solver: diagonally preconditioned primal-dual (Chambolle & Pock 2011; Pock & Chambolle, ICCV
// 2011). The energy is convex but non-smooth (L1 data term, group-L2 and L2 graph terms), which is
// what the primal-dual method solves directly: each iteration is two passes over the pixels, one
// over each pixel's out-edges (duals) and one over its in-edges (primal, via incoming-edge lists
// built with the graph), so one iteration is two data-parallel kernels with no atomics and no
// reductions, and the CPU and GPU run the same per-pixel code and give the same numbers. The
// diagonal preconditioner, with each pixel's variables scaled by its own inverse depth, makes steps
// proportional to the local depth scale and removes any step-size tuning; the graph (neighbour
// offsets as 4-bit dx/dy, weights and duals in binary16) is built once per call. The alternatives
// are worse here: the reference code's Adam needs thousands of steps on this non-smooth energy, and
// IRLS + conjugate gradients needs nested iterations (a re-weighted system per outer step, each
// solved by many CG steps, with a global dot product per CG step) and only minimizes a smoothed
// energy. Measured on the test scenes (tests/refine), 60 iterations reach the energy of a 20x
// longer solve to within 1%.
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
