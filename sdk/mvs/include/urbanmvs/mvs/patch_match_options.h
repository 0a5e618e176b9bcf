// Options of the PatchMatch MVS core. Defaults are the paper's parameters
// (../shared/reference/ALGORITHM.md, "Parameters of the paper"); the YAML section `patch_match:`
// mirrors this struct key for key (configs/default.yaml).
#pragma once

#include <cstdint>
#include <string>

namespace urbanmvs::mvs {

enum class Backend {
  kCpu,   // threads; the reference implementation
  kCuda,  // the GPU (needs a CUDA build and a device)
};
const char* ToString(Backend backend);
bool FromString(const std::string& text, Backend* backend);

struct PatchMatchOptions {
  Backend backend = Backend::kCpu;

  // --- Source views ----------------------------------------------------------------------------
  int num_sources = 4;         // K: source views per reference frame, 1..8
  int max_source_offset = 6;   // search sources among frames i-6 .. i+6 (temporal neighbours first)
  double min_baseline = 0.05;  // metres; closer sources are skipped (a stopped car), >= 0
  // The stereo partner (the rig's second camera at the same instant, where the frames have one:
  // FrameSource::HasRight, e.g. KITTI with dataset.load_right) as one more source view, scored like
  // the temporal ones: it sees moving cars where they are and gives parallax straight ahead, where
  // forward motion gives none. It has no depth map of its own, so the geometric terms leave it out.
  // With num_sources = 8 it takes the place of the farthest temporal source.
  bool stereo_source = true;

  // --- Search range ----------------------------------------------------------------------------
  double min_depth = 0.6;   // metres, > 0 (docs/PROTOCOL.md: 0.6-96 m)
  double max_depth = 96.0;  // metres, > min_depth

  // --- Schedule (each stage switchable for the paper's ablation) --------------------------------
  int num_scales = 3;             // MS: pyramid levels, factor 2 apart; 1 = single scale
  int num_photo_iterations = 3;   // N_photo per level
  int num_planar_iterations = 3;  // N_planar per level (ACMP planar priors); 0 disables them
  // N_geom geometric passes per level over the whole sequence; 0 disables.
  int num_geom_iterations = 2;
  // Red-black iterations within one geometric pass (ACMM's code runs 3), >= 1.
  int geom_pass_iterations = 1;
  bool depth_normal_consistency = true;  // GC: L_cons in the geometric passes
  bool refine = true;  // Ref: the global refiner after each level (needs a refiner)

  // --- Matching cost: bilateral NCC, 11x11 window with stride 2 ---------------------------------
  float sigma_spatial = 5.f;  // pixels, > 0
  float sigma_color = 3.f;    // intensity levels (0-255), > 0

  // --- View selection (ACMH/ACMP) ----------------------------------------------------------------
  float good_threshold = 0.8f;  // tau(t) = good_threshold * exp(-t^2 / 90), in (0, 2)
  float bad_threshold = 1.2f;   // in (good_threshold, 2]
  int num_view_samples = 15;    // Monte-Carlo draws per pixel, >= 1

  // --- Refinement of hypotheses ------------------------------------------------------------------
  float perturbation = 0.02f;  // relative depth perturbation at t = 0 (halved every iteration);
                               // normals by perturbation * pi radians; in (0, 1)

  // --- Planar priors (ACMP) ----------------------------------------------------------------------
  float support_cost_threshold = 0.1f;  // a support point needs cost below this, in (0, 2)
  int support_cell_size = 5;            // one support point per cell of this many pixels, >= 1
  // sigma_a, degrees, > 0 (sigma_d = (max_depth - min_depth) / 64).
  float prior_sigma_angle_deg = 5.f;

  // --- Geometric consistency (ACMM) and depth-normal consistency (the paper) ---------------------
  float lambda_rep = 0.1f;   // weight of L_rep, >= 0
  float tau = 2.f;           // pixels: the reprojection error is clamped at tau, > 0
  float lambda_cons = 0.1f;  // weight of L_cons, >= 0

  // --- Multi-scale (ACMM) ------------------------------------------------------------------------
  float upsample_sigma_spatial = 0.5f;  // joint bilateral upsampling, coarse pixels, > 0
  float upsample_sigma_range = 25.5f;   // intensity levels (0-255), > 0
  int upsample_radius = 2;              // coarse pixels, >= 1
  float detail_margin = 0.1f;  // detail restorer: keep a fine hypothesis only if its cost is lower
                               // than the upsampled one's by this margin, >= 0

  // --- Ground hypothesis -------------------------------------------------------------------------
  // The road plane from the rig: a plane ground_height metres below the camera whose normal is the
  // camera's up axis (-y) made orthogonal to the direction of travel (the trajectory runs along the
  // road, which also corrects the camera's pitch). Every pixel update also scores that plane where
  // the pixel's ray meets it within the depth range; it wins only where it fits the images better
  // than the other hypotheses. 0 = off; else (0, 100] metres (KITTI's cameras: 1.65).
  double ground_height = 0.0;
  // With a ground plane, no surface lies more than this far below it (metres; 0 = no such limit,
  // else in (0, 100]): a hypothesis whose point would be underground is not scored. A car that
  // drives ahead at the recording car's speed has no parallax and matches best at the far end of
  // the range; below the horizon that depth is underground, so the floor keeps it from winning. The
  // tolerance covers what the plane misses: the camera's pitch against the road, camber, dips.
  double ground_floor_tolerance = 0.0;

  // --- Seeds -------------------------------------------------------------------------------------
  float seed_depth_noise = 0.02f;     // relative Gaussian perturbation of seeded depths, >= 0
  float seed_normal_noise_deg = 3.f;  // degrees, Gaussian perturbation of seeded normals, >= 0
  // The seed prior: seeded pixels keep a soft prior on their seed's depth at every level and in
  // every pass (ACMP's prior form, width seed_prior_sigma * seed depth); seeds are also re-injected
  // at every level where the hypothesis is unreliable. 0 = seeds only initialize the coarsest level
  // (the paper). >= 0.
  float seed_prior_sigma = 0.05f;
  // Weight of the seed prior against the photometric cost (the log term of ACMP's prior form; 1 =
  // the planar prior's weight). A depth sensor's seed is more trustworthy than a planar prior: on
  // KITTI 04 at quarter resolution with 5 % LiDAR seeds, weight 1 left seeded pixels at 3x the
  // seeds' own error (AbsRel 0.076 vs 0.024), weight 4 at the seeds' error (0.025;
  // docs/BENCHMARKS.md). > 0.
  float seed_prior_weight = 4.f;
  // What the result keeps of its seeds (mvs/seed_fallback.h; needs SeedMap::fallback, which the
  // seed providers fill): at the end the seed planes stay, and between them a pixel keeps
  // PatchMatch's depth only where its cost is below seed_fallback_cost and at least
  // seed_fallback_views source views agree with it (fusion's check: reprojection < 2 px, depth
  // within 1 %; counted after the geometric passes: without them no result is verified and
  // seed_fallback_views > 0 keeps the seeds everywhere); elsewhere it takes the seeds' fallback
  // (LiDAR, stereo: the gaps filled along the image's edges). seed_fallback_cost 0 = off (the seeds
  // only guide PatchMatch, the paper), in [0, 2]; seed_fallback_views in [0, num_sources]. Chosen
  // on KITTI raw drive 0013 and confirmed on odometry 04 (docs/BENCHMARKS.md).
  float seed_fallback_cost = 0.2f;
  int seed_fallback_views = 2;

  // --- Execution ---------------------------------------------------------------------------------
  uint64_t random_seed = 0;  // key of the counter-based random numbers: same seed, same result
  int num_threads = 0;       // CPU backend threads; 0 = all cores
  int gpu_streams = 4;       // CUDA backend: frames processed concurrently, >= 1
  // CUDA backend: compute bit-identically to the CPU reference (software interpolation, no fused
  // multiply-add; about 3x slower). For tests and debugging; results of the default kernels differ
  // from the CPU's only by the chaotic spread of last-bit differences, not in their statistics.
  bool cuda_exact_arithmetic = false;

  bool Check(std::string* error) const;
};

template <typename Visitor>
void VisitFields(PatchMatchOptions& o, Visitor& v) {
  v("backend", o.backend);
  v("num_sources", o.num_sources);
  v("max_source_offset", o.max_source_offset);
  v("min_baseline", o.min_baseline);
  v("stereo_source", o.stereo_source);
  v("min_depth", o.min_depth);
  v("max_depth", o.max_depth);
  v("num_scales", o.num_scales);
  v("num_photo_iterations", o.num_photo_iterations);
  v("num_planar_iterations", o.num_planar_iterations);
  v("num_geom_iterations", o.num_geom_iterations);
  v("geom_pass_iterations", o.geom_pass_iterations);
  v("depth_normal_consistency", o.depth_normal_consistency);
  v("refine", o.refine);
  v("sigma_spatial", o.sigma_spatial);
  v("sigma_color", o.sigma_color);
  v("good_threshold", o.good_threshold);
  v("bad_threshold", o.bad_threshold);
  v("num_view_samples", o.num_view_samples);
  v("perturbation", o.perturbation);
  v("support_cost_threshold", o.support_cost_threshold);
  v("support_cell_size", o.support_cell_size);
  v("prior_sigma_angle_deg", o.prior_sigma_angle_deg);
  v("lambda_rep", o.lambda_rep);
  v("tau", o.tau);
  v("lambda_cons", o.lambda_cons);
  v("upsample_sigma_spatial", o.upsample_sigma_spatial);
  v("upsample_sigma_range", o.upsample_sigma_range);
  v("upsample_radius", o.upsample_radius);
  v("detail_margin", o.detail_margin);
  v("ground_height", o.ground_height);
  v("ground_floor_tolerance", o.ground_floor_tolerance);
  v("seed_depth_noise", o.seed_depth_noise);
  v("seed_normal_noise_deg", o.seed_normal_noise_deg);
  v("seed_prior_sigma", o.seed_prior_sigma);
  v("seed_prior_weight", o.seed_prior_weight);
  v("seed_fallback_cost", o.seed_fallback_cost);
  v("seed_fallback_views", o.seed_fallback_views);
  v("random_seed", o.random_seed);
  v("num_threads", o.num_threads);
  v("gpu_streams", o.gpu_streams);
  v("cuda_exact_arithmetic", o.cuda_exact_arithmetic);
}

}  // namespace urbanmvs::mvs
