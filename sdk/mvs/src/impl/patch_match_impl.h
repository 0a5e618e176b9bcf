// The per-pixel math of PatchMatch MVS, shared by the CPU backend (loops in cpu/) and the CUDA
// kernels (cuda/). One copy: every formula of ../shared/reference/ALGORITHM.md ("PatchMatch core",
// "planar priors", "geometric consistency", "depth-normal consistency") lives here and only here.
//
// clang-format off
// Memory layout (both backends): one frame at one pyramid level, row-major arrays of width * height:
//   planes  Plane {nx, ny, nz, depth}: unit normal in the reference camera frame (facing the camera)
//           and the z-depth at this pixel; 16 bytes, the layout of a CUDA float4.
//   costs   aggregated photometric cost (1 - NCC, in [0, 2]) of the current hypothesis.
//   views   bitmask of the source views selected for the pixel by the last evaluation.
//   priors  optional planar prior per pixel (depth 0 = none).
//   seeds   optional seed plane per pixel at this level (depth 0 = none): the seed prior.
// clang-format on
// A red-black update writes only pixels of one colour ((x + y) % 2 == colour) and reads only pixels
// of the other colour, so the result does not depend on the order in which pixels are processed.
#pragma once

#include "impl/image_sampler_impl.h"
#include "urbanmvs/hd/hd.h"
#include "urbanmvs/hd/math.h"
#include "urbanmvs/hd/philox.h"
#include "urbanmvs/hd/reprojection.h"

namespace urbanmvs::mvs::impl {

using hd::Intrinsics;
using hd::Mat3f;
using hd::Rigid;
using hd::Vec2f;
using hd::Vec3f;

constexpr int kMaxSources = 8;
// Matching window: 11x11 sampled with stride 2 (offsets -5, -3, -1, 1, 3, 5): 36 samples.
constexpr int kPatchRadius = 5;
constexpr int kPatchStep = 2;
constexpr int kPatchSide = 6;
constexpr int kPatchSamples = kPatchSide * kPatchSide;
constexpr float kMaxCost = 2.f;
constexpr int kNumCandidates = 8;
constexpr int kNumRefinements = 5;

struct Plane {
  float nx, ny, nz, depth;
};

UMVS_HD Vec3f NormalOf(const Plane& p) { return {p.nx, p.ny, p.nz}; }
UMVS_HD Plane MakePlane(Vec3f n, float depth) { return {n.x, n.y, n.z, depth}; }

// Constants of the cost and of view selection (PatchMatchOptions, ../shared/reference/ALGORITHM.md
// defaults).
struct CostParams {
  float sigma_spatial = 5.f;    // bilateral weight, pixels
  float sigma_color = 3.f;      // bilateral weight, intensity (0..255)
  float min_variance = 1e-5f;   // below: the patch has no texture, cost = kMaxCost
  float good_threshold = 0.8f;  // tau(t) = good_threshold * exp(-t^2 / good_decay)
  float good_decay = 90.f;
  float bad_threshold = 1.2f;
  int num_view_samples = 15;  // Monte-Carlo draws of the view selection
  float view_prior_selected = 0.9f;
  float view_prior_other = 0.1f;
};

struct SourceView {
  ImageSampler image;
  const uint8_t* mask = nullptr;  // optional, 0 = ignore the pixel
  Intrinsics K;
  Mat3f A;          // K_i R_i K0^-1 (plane-induced homography: H = A - b c^T / delta)
  Vec3f b;          // K_i t_i
  Rigid T_src_ref;  // X_i = R X_0 + t
  // The view's depth at this level from the previous pass (geometric terms).
  const float* depth = nullptr;
};

// The homography parts of a source view: A = K_s R K0^-1 and b = K_s t for X_s = R X_0 + t.
inline void SetSourceGeometry(SourceView& s, const Intrinsics& K0, const Intrinsics& Ks,
                              const Rigid& T_src_ref) {
  const Mat3f K0_inv{
      {1.f / K0.fx, 0.f, -K0.cx / K0.fx, 0.f, 1.f / K0.fy, -K0.cy / K0.fy, 0.f, 0.f, 1.f}};
  const Mat3f Kmat{{Ks.fx, 0.f, Ks.cx, 0.f, Ks.fy, Ks.cy, 0.f, 0.f, 1.f}};
  s.K = Ks;
  s.T_src_ref = T_src_ref;
  s.A = Kmat * (T_src_ref.R * K0_inv);
  s.b = Kmat * T_src_ref.t;
}

// Everything one pixel update reads and writes. Trivially copyable: passed by value to CUDA
// kernels.
struct FrameView {
  ImageSampler ref;
  const uint8_t* ref_mask = nullptr;  // optional, 0 = not reconstructed
  Intrinsics K0;
  int num_sources = 0;
  SourceView src[kMaxSources];
  Plane* planes = nullptr;
  float* costs = nullptr;
  uint32_t* views = nullptr;
  const Plane* priors = nullptr;
  const Plane* seeds = nullptr;
  // The ground hypothesis: the plane {X : ground_normal . X = -ground_height} (normal up, facing
  // the camera above it); ground_height 0 = none.
  Vec3f ground_normal{0.f, -1.f, 0.f};
  float ground_height = 0.f;
  // No surface lies below the plane ground_floor metres under the camera (the ground plane lowered
  // by the tolerance): hypotheses beyond it are not scored. 0 = no floor.
  float ground_floor = 0.f;
  float min_depth = 0.f, max_depth = 0.f;
  CostParams cost;
  uint32_t key0 = 0, key1 = 0;  // random-number key: (seed, frame/level)
};

// What changes from one checkerboard pass to the next.
struct PassParams {
  int iteration = 0;           // t within the level (view-selection threshold tau(t), perturbation)
  int color = 0;               // update pixels with (x + y) % 2 == color
  uint32_t step = 0;           // unique per pass: random-number counter
  float perturbation = 0.02f;  // relative depth perturbation; normals by perturbation * pi rad
  bool planar = false;         // ACMP planar prior term
  float sigma_depth = 1.f;     // metres
  float sigma_angle = 0.0873f;  // radians (5 degrees)
  bool geometric = false;       // reprojection term lambda_rep * min(err, tau)
  float lambda_rep = 0.1f;
  float tau = 2.f;           // pixels
  bool consistency = false;  // depth-normal consistency term lambda_cons * L_cons
  float lambda_cons = 0.1f;
  float seed_sigma = 0.05f;  // relative depth: width of the seed prior (seeded pixels, every pass)
  float seed_weight = 1.f;   // weight of the seed prior's log term (ACMP's planar prior: 1)
};

// ---------------------------------------------------------------------------------------------------
// Hypotheses
// ---------------------------------------------------------------------------------------------------

UMVS_HD bool DepthInRange(const FrameView& f, float depth) {
  return depth >= f.min_depth && depth <= f.max_depth;
}

// Depth at pixel (u, v) of the plane through `depth_q * ray_q` with normal n; 0 if the ray misses
// it.
UMVS_HD float PlaneDepthAt(Vec3f n, float depth_q, Vec3f ray_q, Vec3f ray_p) {
  const float denom = hd::Dot(n, ray_p);
  if (denom >= -1e-6f) return 0.f;
  return depth_q * hd::Dot(n, ray_q) / denom;
}

// Depth of the ground plane along `ray`; 0 where there is no ground plane, the ray does not meet it
// (at or above the horizon) or meets it outside the depth range.
UMVS_HD float GroundDepth(const FrameView& f, Vec3f ray) {
  const float denom = hd::Dot(f.ground_normal, ray);
  if (!(f.ground_height > 0.f) || denom >= -1e-6f) return 0.f;
  const float d = -f.ground_height / denom;
  return DepthInRange(f, d) ? d : 0.f;
}

// Whether a hypothesis of depth `depth` at pixel (x, y) stays above the floor (always without one
// and for rays at or above the horizon). The pixel's ray is computed only where there is a floor:
// this runs for every scored hypothesis.
UMVS_HD bool AboveFloor(const FrameView& f, int x, int y, float depth) {
  if (!(f.ground_floor > 0.f)) return true;
  const Vec3f ray = hd::PixelRay(f.K0, static_cast<float>(x), static_cast<float>(y));
  const float denom = hd::Dot(f.ground_normal, ray);
  return denom >= -1e-6f || depth * denom >= -f.ground_floor;
}

// Uniform in inverse depth over [min_depth, max_depth]: perspective puts most pixels near.
UMVS_HD float RandomDepth(const FrameView& f, hd::RandomStream& rng) {
  const float inv_far = 1.f / f.max_depth, inv_near = 1.f / f.min_depth;
  return 1.f / (inv_far + rng.Uniform() * (inv_near - inv_far));
}

// A uniformly random unit normal, flipped to face the camera along `ray`.
UMVS_HD Vec3f RandomNormal(Vec3f ray, hd::RandomStream& rng) {
  Vec3f n = rng.UnitVector();
  if (hd::Dot(n, ray) > 0.f) n = -n;
  return n;
}

// n rotated by random angles in [-max_angle, max_angle] about each axis (small-angle), still facing
// the camera.
UMVS_HD Vec3f PerturbNormal(Vec3f n, Vec3f ray, float max_angle, hd::RandomStream& rng) {
  const Vec3f a{max_angle * (2.f * rng.Uniform() - 1.f), max_angle * (2.f * rng.Uniform() - 1.f),
                max_angle * (2.f * rng.Uniform() - 1.f)};
  const Vec3f p = hd::Normalized(n + hd::Cross(a, n));
  return hd::Dot(p, ray) < 0.f ? p : n;
}

// ---------------------------------------------------------------------------------------------------
// Bilateral-weighted NCC
// ---------------------------------------------------------------------------------------------------

// The reference side of the matching window, computed once per pixel update: bilateral weights w_k,
// the weighted-centred intensities w_k * (r_k - mean), and the weighted variance. Two storages with
// one interface: RefPatch (local arrays: the CPU) and StridedRefPatch (shared memory, one column
// per thread, so a warp's accesses hit distinct banks: the CUDA kernels).
struct RefPatch {
  float w_[kPatchSamples];
  float wr_[kPatchSamples];
  float sum_w;
  float var;
  UMVS_HD float w(int k) const { return w_[k]; }
  UMVS_HD float wr(int k) const { return wr_[k]; }
  UMVS_HD void set_w(int k, float v) { w_[k] = v; }
  UMVS_HD void set_wr(int k, float v) { wr_[k] = v; }
};

struct StridedRefPatch {
  float* base;  // w(k) at base[k * stride], wr(k) at base[(kPatchSamples + k) * stride]
  int stride;
  float sum_w;
  float var;
  UMVS_HD float w(int k) const { return base[k * stride]; }
  UMVS_HD float wr(int k) const { return base[(kPatchSamples + k) * stride]; }
  UMVS_HD void set_w(int k, float v) { base[k * stride] = v; }
  UMVS_HD void set_wr(int k, float v) { base[(kPatchSamples + k) * stride] = v; }
};

UMVS_HD float PatchOffset(int i) { return static_cast<float>(-kPatchRadius + kPatchStep * i); }

template <class Patch>
UMVS_HD void BuildRefPatch(const FrameView& f, int x, int y, Patch& p) {
  const float center = f.ref.At(x, y);
  const float inv_s = 1.f / (2.f * f.cost.sigma_spatial * f.cost.sigma_spatial);
  const float inv_c = 1.f / (2.f * f.cost.sigma_color * f.cost.sigma_color);
  float sw = 0.f, swr = 0.f, swrr = 0.f;
#if defined(__CUDA_ARCH__)
#pragma unroll
#endif
  for (int k = 0; k < kPatchSamples; ++k) {
    const int dx = -kPatchRadius + kPatchStep * (k % kPatchSide);
    const int dy = -kPatchRadius + kPatchStep * (k / kPatchSide);
    const float r = f.ref.At(x + dx, y + dy);
    const float dist = sqrtf(static_cast<float>(dx * dx + dy * dy));
    const float w = hd::Exp(-dist * inv_s - fabsf(r - center) * inv_c);
    p.set_w(k, w);
    p.set_wr(k, r);
    sw += w;
    swr += w * r;
    swrr += w * r * r;
  }
  const float mean = swr / sw;
#if defined(__CUDA_ARCH__)
#pragma unroll
#endif
  for (int k = 0; k < kPatchSamples; ++k) p.set_wr(k, p.w(k) * (p.wr(k) - mean));
  p.sum_w = sw;
  p.var = swrr / sw - mean * mean;
}

// Where the window sample at offset (dx, dy) from the pixel lands in the source image under H,
// given the projection `center` of the pixel itself.
UMVS_HD Vec2f WindowSample(const Mat3f& H, Vec3f center, float dx, float dy) {
  const float rx = center.x + dy * H.m[1], ry = center.y + dy * H.m[4], rz = center.z + dy * H.m[7];
  const float inv_z = 1.f / (rz + dx * H.m[6]);
  return {(rx + dx * H.m[0]) * inv_z, (ry + dx * H.m[3]) * inv_z};
}

// The bilinear intensities of the whole window (sample k at offsets PatchOffset(k % kPatchSide),
// PatchOffset(k / kPatchSide)), read from `pixels`: the image's bytes or its float copy.
template <class Pixel>
UMVS_HD void WindowValues(const ImageSampler& image, const Pixel* pixels, const Mat3f& H,
                          Vec3f center, float* val) {
  for (int k = 0; k < kPatchSamples; ++k) {
    const Vec2f q =
        WindowSample(H, center, PatchOffset(k % kPatchSide), PatchOffset(k / kPatchSide));
    val[k] = ImageSampler::Interpolate(pixels, image.Locate(q.x, q.y));
  }
}

// 1 - NCC of the reference window at (x, y) against source view `s` under hypothesis `plane`.
// kMaxCost if the centre projects behind the source camera, outside its image or into its mask, or
// if either window has (almost) no variance.
template <class Patch>
UMVS_HD float MatchingCost(const FrameView& f, const Patch& ref, const SourceView& s, int x, int y,
                           const Plane& plane) {
  if (ref.var < f.cost.min_variance) return kMaxCost;
  // Plane n^T X + delta = 0 through X_p = depth * ray_p; H = A - b c^T / delta with c = K0^-T n.
  const Vec3f n = NormalOf(plane);
  const Vec3f ray = hd::PixelRay(f.K0, static_cast<float>(x), static_cast<float>(y));
  const float delta = -plane.depth * hd::Dot(n, ray);
  if (!(delta > 0.f)) return kMaxCost;
  const Vec3f c{n.x / f.K0.fx, n.y / f.K0.fy,
                n.z - n.x * f.K0.cx / f.K0.fx - n.y * f.K0.cy / f.K0.fy};
  const float inv_delta = 1.f / delta;
  Mat3f H;
  H.m[0] = s.A.m[0] - s.b.x * c.x * inv_delta;
  H.m[1] = s.A.m[1] - s.b.x * c.y * inv_delta;
  H.m[2] = s.A.m[2] - s.b.x * c.z * inv_delta;
  H.m[3] = s.A.m[3] - s.b.y * c.x * inv_delta;
  H.m[4] = s.A.m[4] - s.b.y * c.y * inv_delta;
  H.m[5] = s.A.m[5] - s.b.y * c.z * inv_delta;
  H.m[6] = s.A.m[6] - s.b.z * c.x * inv_delta;
  H.m[7] = s.A.m[7] - s.b.z * c.y * inv_delta;
  H.m[8] = s.A.m[8] - s.b.z * c.z * inv_delta;
  const Vec3f center = H * Vec3f{static_cast<float>(x), static_cast<float>(y), 1.f};
  if (!(center.z > 0.f)) return kMaxCost;
  const float cu = center.x / center.z, cv = center.y / center.z;
  if (!hd::InImage(s.K, cu, cv)) return kMaxCost;
  if (s.mask != nullptr) {
    const int mx = static_cast<int>(cu + 0.5f), my = static_cast<int>(cv + 0.5f);
    if (s.mask[my * s.K.width + mx] == 0) return kMaxCost;
  }
  // The window's sums in kLanes interleaved partial sums (sample k into sum k % kLanes), added in
  // pairs at the end: the CPU's loops vectorize and the exact CUDA kernels round like them. The
  // default kernels keep one running sum (fewer registers).
#if defined(__CUDA_ARCH__) && !defined(UMVS_EXACT_ARITHMETIC)
  constexpr int kLanes = 1;
#else
  constexpr int kLanes = 4;
#endif
  float sws[kLanes], swss[kLanes], swrs[kLanes];
  for (int l = 0; l < kLanes; ++l) sws[l] = swss[l] = swrs[l] = 0.f;
#if defined(__CUDA_ARCH__)
#pragma unroll
  for (int ky = 0; ky < kPatchSide; ++ky) {
#pragma unroll
    for (int kx = 0; kx < kPatchSide; ++kx) {
      const int k = ky * kPatchSide + kx;
      const Vec2f q = WindowSample(H, center, PatchOffset(kx), PatchOffset(ky));
      const float v = s.image.Bilinear(q.x, q.y);
      const float wv = ref.w(k) * v;
      sws[k % kLanes] += wv;
      swss[k % kLanes] += wv * v;
      swrs[k % kLanes] += ref.wr(k) * v;
    }
  }
#else
  // The CPU: the samples' intensities in one loop (no dependence between samples, so it
  // vectorizes, from the float copy of the image where there is one), the sums in another.
  float val[kPatchSamples];
  if (s.image.values != nullptr) {
    WindowValues(s.image, s.image.values, H, center, val);
  } else {
    WindowValues(s.image, s.image.data, H, center, val);
  }
  for (int k = 0; k < kPatchSamples; k += kLanes) {
    for (int l = 0; l < kLanes; ++l) {
      const float v = val[k + l];
      const float wv = ref.w(k + l) * v;
      sws[l] += wv;
      swss[l] += wv * v;
      swrs[l] += ref.wr(k + l) * v;
    }
  }
#endif
  for (int l = kLanes / 2; l > 0; l /= 2) {
    for (int i = 0; i < l; ++i) {
      sws[i] += sws[i + l];
      swss[i] += swss[i + l];
      swrs[i] += swrs[i + l];
    }
  }
  const float mean = sws[0] / ref.sum_w;
  const float var = swss[0] / ref.sum_w - mean * mean;
  if (var < f.cost.min_variance) return kMaxCost;
  const float ncc = (swrs[0] / ref.sum_w) / sqrtf(ref.var * var);
  return fminf(kMaxCost, fmaxf(0.f, 1.f - ncc));
}

// ---------------------------------------------------------------------------------------------------
// Geometric terms
// ---------------------------------------------------------------------------------------------------

UMVS_HD float ReprojectionTerm(const FrameView& f, const SourceView& s, int x, int y, float depth,
                               float tau) {
  if (s.depth == nullptr) return tau;
  const float e = hd::ReprojectionError(f.K0, s.K, s.T_src_ref, s.depth, static_cast<float>(x),
                                        static_cast<float>(y), depth);
  return e < 0.f ? tau : fminf(e, tau);
}

// Fusion's multi-view check of the pixel's current depth (docs/PROTOCOL.md's mv-filter): the number
// of source views whose published depth maps the pixel back within max_reprojection pixels at a
// depth within max_relative_depth of its own. 0 where the pixel has no depth.
UMVS_HD int ConsistentViews(const FrameView& f, int x, int y, float max_reprojection,
                            float max_relative_depth) {
  const float d = f.planes[y * f.K0.width + x].depth;
  if (!(d > 0.f)) return 0;
  int n = 0;
  for (int i = 0; i < f.num_sources; ++i) {
    const SourceView& s = f.src[i];
    if (s.depth == nullptr) continue;
    float back = 0.f;
    const float e = hd::ReprojectionError(f.K0, s.K, s.T_src_ref, s.depth, static_cast<float>(x),
                                          static_cast<float>(y), d, &back);
    if (e >= 0.f && e < max_reprojection && fabsf(back - d) < max_relative_depth * d) ++n;
  }
  return n;
}

// L_cons: mean distance (relative to the pixel's depth) of the neighbours' current 3D points to the
// hypothesis' tangent plane, weighted by intensity similarity exp(-|I(q) - I(p)|) on [0, 1]
// intensities. The window is 5x5; only neighbours of the other checkerboard colour are read (they
// are not being written).
UMVS_HD float ConsistencyTerm(const FrameView& f, int x, int y, const Plane& h) {
  const Vec3f n = NormalOf(h);
  const Vec3f Xp = h.depth * hd::PixelRay(f.K0, static_cast<float>(x), static_cast<float>(y));
  const float ip = f.ref.At(x, y);
  float sum = 0.f, sum_w = 0.f;
  for (int dy = -2; dy <= 2; ++dy) {
    for (int dx = -2; dx <= 2; ++dx) {
      if (((dx + dy) & 1) == 0) continue;
      const int qx = x + dx, qy = y + dy;
      if (qx < 0 || qy < 0 || qx >= f.K0.width || qy >= f.K0.height) continue;
      const float dq = f.planes[qy * f.K0.width + qx].depth;
      if (!(dq > 0.f)) continue;
      const Vec3f Xq = dq * hd::PixelRay(f.K0, static_cast<float>(qx), static_cast<float>(qy));
      const float w = hd::Exp(-fabsf(f.ref.At(qx, qy) - ip) * (1.f / 255.f));
      sum += w * fabsf(hd::Dot(n, Xq - Xp));
      sum_w += w;
    }
  }
  return sum_w > 0.f ? sum / (h.depth * sum_w) : 0.f;
}

// ---------------------------------------------------------------------------------------------------
// Scoring of hypotheses
// ---------------------------------------------------------------------------------------------------

// The per-view photometric costs of one hypothesis. kViews >= f.num_sources is the compile-time
// bound of the per-view loops (so that per-view arrays stay in registers on the GPU).
template <int kViews, class Patch>
UMVS_HD void ViewCosts(const FrameView& f, const Patch& ref, int x, int y, const Plane& h,
                       float* costs) {
  const bool valid = h.depth > 0.f && DepthInRange(f, h.depth) && AboveFloor(f, x, y, h.depth);
#if defined(__CUDA_ARCH__)
#pragma unroll
#endif
  for (int i = 0; i < kViews; ++i) {
    costs[i] = valid && i < f.num_sources ? MatchingCost(f, ref, f.src[i], x, y, h) : kMaxCost;
  }
}

template <int kViews>
UMVS_HD float Aggregate(const FrameView& f, const float* costs, const float* weights, float sum_w) {
  float s = 0.f;
#if defined(__CUDA_ARCH__)
#pragma unroll
#endif
  for (int i = 0; i < kViews; ++i) {
    if (i < f.num_sources) s += weights[i] * costs[i];
  }
  return s / sum_w;
}

// The selection score (lower is better) of a hypothesis whose aggregated photometric cost is
// `photo`. The base is the photometric cost, plus in geometric passes sum_i w_i lambda_rep L_rep_i
// / sum w + lambda_cons L_cons. With a prior plane the score is ACMP's -log(exp(-b^2 / 0.18) (0.5 +
// G)) = b^2 / 0.18 - log(0.5 + G), where G measures the agreement with the prior: for the planar
// prior (planar passes) G = exp(-dd^2 / 2 sigma_d^2) exp(-da^2 / 2 sigma_a^2) with dd the depth
// difference and da the normal angle. A seeded pixel (every pass) has G = exp(-dd^2 / 2 (seed_sigma
// d_seed)^2) and its log term weighted by seed_weight: a seed survives unless photometric evidence
// clearly beats it.
template <int kViews>
UMVS_HD float Score(const FrameView& f, const PassParams& pass, int x, int y, const Plane& h,
                    float photo, const float* weights, float sum_w, const Plane* prior,
                    bool seeded) {
  float base = photo;
  if (pass.geometric) {
    if (h.depth > 0.f && DepthInRange(f, h.depth)) {
      float rep = 0.f;
#if defined(__CUDA_ARCH__)
#pragma unroll
#endif
      for (int i = 0; i < kViews; ++i) {
        if (i < f.num_sources && weights[i] > 0.f) {
          rep += weights[i] * ReprojectionTerm(f, f.src[i], x, y, h.depth, pass.tau);
        }
      }
      base += pass.lambda_rep * rep / sum_w;
      if (pass.consistency) base += pass.lambda_cons * ConsistencyTerm(f, x, y, h);
    } else {
      base += pass.lambda_rep * pass.tau;
    }
  }
  if (prior == nullptr) return base;
  const float dd = h.depth - prior->depth;
  float g;
  if (seeded) {
    const float sd = pass.seed_sigma * prior->depth;
    g = hd::Exp(-dd * dd / (2.f * sd * sd));
    return base * base / 0.18f - pass.seed_weight * hd::Log(0.5f + g);
  } else {
    const float cos_a = fminf(1.f, fmaxf(-1.f, hd::Dot(NormalOf(h), NormalOf(*prior))));
    const float da = hd::Acos(cos_a);
    g = hd::Exp(-dd * dd / (2.f * pass.sigma_depth * pass.sigma_depth)) *
        hd::Exp(-da * da / (2.f * pass.sigma_angle * pass.sigma_angle));
  }
  return base * base / 0.18f - hd::Log(0.5f + g);
}

// ---------------------------------------------------------------------------------------------------
// Candidates: adaptive checkerboard sampling (ACMH), 8 regions
// ---------------------------------------------------------------------------------------------------

// Index of the lowest-cost pixel of each of the 8 regions around (x, y), or -1 where a region is
// empty: 4 near V-shapes (up, down, left, right: the pixel one step away and the V of 2 x 2 pixels
// behind it) and 4 far strips of 11 pixels at distances 3, 5, ..., 23. All are of the other
// checkerboard colour.
UMVS_HD void GatherCandidates(const FrameView& f, int x, int y, int* out) {
  const int w = f.K0.width, h = f.K0.height;
  const int dirs[4][2] = {{0, -1}, {0, 1}, {-1, 0}, {1, 0}};
  for (int d = 0; d < 4; ++d) {
    const int ax = dirs[d][0], ay = dirs[d][1];  // along the direction
    const int px = -ay, py = ax;                 // perpendicular
    // Near: (1 step), then (1 + i steps) +- i sideways, i = 1, 2.
    int best = -1;
    float best_cost = 1e30f;
    for (int i = 0; i < 3; ++i) {
      for (int side = -1; side <= 1; side += 2) {
        if (i == 0 && side == 1) continue;
        const int qx = x + ax * (1 + i) + side * i * px, qy = y + ay * (1 + i) + side * i * py;
        if (qx < 0 || qy < 0 || qx >= w || qy >= h) continue;
        const int q = qy * w + qx;
        const float c = f.costs[q];
        if (c < best_cost) {
          best_cost = c;
          best = q;
        }
      }
    }
    out[2 * d] = best;
    best = -1;
    best_cost = 1e30f;
    for (int i = 0; i < 11; ++i) {
      const int dist = 3 + 2 * i;
      const int qx = x + ax * dist, qy = y + ay * dist;
      if (qx < 0 || qy < 0 || qx >= w || qy >= h) break;
      const int q = qy * w + qx;
      const float c = f.costs[q];
      if (c < best_cost) {
        best_cost = c;
        best = q;
      }
    }
    out[2 * d + 1] = best;
  }
}

// The hypothesis of neighbour q propagated to pixel (x, y): q's plane evaluated along p's ray.
UMVS_HD Plane PropagatedPlane(const FrameView& f, int q, int x, int y) {
  const Plane pq = f.planes[q];
  const int qx = q % f.K0.width, qy = q / f.K0.width;
  const Vec3f n = NormalOf(pq);
  const float d =
      PlaneDepthAt(n, pq.depth, hd::PixelRay(f.K0, static_cast<float>(qx), static_cast<float>(qy)),
                   hd::PixelRay(f.K0, static_cast<float>(x), static_cast<float>(y)));
  return MakePlane(n, d);
}

// ---------------------------------------------------------------------------------------------------
// View selection (ACMH/ACMP multi-hypothesis joint view selection)
// ---------------------------------------------------------------------------------------------------

template <int kViews>
UMVS_HD uint32_t SelectViews(const FrameView& f, const PassParams& pass, int x, int y,
                             const float (*cand_costs)[kViews], hd::RandomStream& rng,
                             float* weights) {
  const float t = static_cast<float>(pass.iteration);
  const float good = f.cost.good_threshold * hd::Exp(-t * t / f.cost.good_decay);
  const int w = f.K0.width, h = f.K0.height;
  float prob[kViews];
  float total = 0.f;
#if defined(__CUDA_ARCH__)
#pragma unroll
#endif
  for (int i = 0; i < kViews; ++i) {
    prob[i] = 0.f;
    weights[i] = 0.f;
    if (i >= f.num_sources) continue;
    int n_good = 0, n_bad = 0;
    float sum_good = 0.f;
    for (int j = 0; j < kNumCandidates; ++j) {
      const float c = cand_costs[j][i];
      if (c < good) {
        ++n_good;
        sum_good += hd::Exp(-c * c / 0.18f);
      } else if (c > f.cost.bad_threshold) {
        ++n_bad;
      }
    }
    float score = 0.f;
    if (n_good > 2 && n_bad < 3) {
      score = sum_good / n_good;
    } else if (n_bad < 3) {
      score = hd::Exp(-good * good / 0.32f);
    }
    // Prior: the four direct neighbours' selections of the last evaluation.
    float prior = 0.f;
    const int nx[4] = {x, x, x - 1, x + 1}, ny[4] = {y - 1, y + 1, y, y};
    for (int k = 0; k < 4; ++k) {
      if (nx[k] < 0 || ny[k] < 0 || nx[k] >= w || ny[k] >= h) continue;
      prior += (f.views[ny[k] * w + nx[k]] >> i) & 1u ? f.cost.view_prior_selected
                                                      : f.cost.view_prior_other;
    }
    prob[i] = score * prior;
    total += prob[i];
  }
  uint32_t mask = 0;
  if (!(total > 0.f)) {
    // No view is trustworthy for any candidate: weigh all equally this time.
    for (int i = 0; i < f.num_sources; ++i) weights[i] = 1.f;
    return 0u;
  }
  for (int s = 0; s < f.cost.num_view_samples; ++s) {
    // Inverse-CDF draw; the last view of non-zero probability takes what rounding leaves over.
    float r = rng.Uniform() * total;
    int pick = -1;
#if defined(__CUDA_ARCH__)
#pragma unroll
#endif
    for (int i = 0; i < kViews; ++i) {
      if (prob[i] > 0.f && (pick < 0 || r >= 0.f)) pick = i;
      r -= prob[i];
    }
#if defined(__CUDA_ARCH__)
#pragma unroll
#endif
    for (int i = 0; i < kViews; ++i) {
      if (i == pick) weights[i] += 1.f;
    }
    mask |= 1u << pick;
  }
  return mask;
}

// ---------------------------------------------------------------------------------------------------
// The update of one pixel in one checkerboard pass
// ---------------------------------------------------------------------------------------------------

template <int kViews, class Patch>
UMVS_HD void UpdatePixel(const FrameView& f, const PassParams& pass, int x, int y, Patch& ref) {
  const int w = f.K0.width;
  const int idx = y * w + x;
  if (f.ref_mask != nullptr && f.ref_mask[idx] == 0) return;
  BuildRefPatch(f, x, y, ref);
  hd::RandomStream rng(f.key0, f.key1, static_cast<uint32_t>(idx), pass.step);

  int cand[kNumCandidates];
  GatherCandidates(f, x, y, cand);
  Plane hyp[kNumCandidates];
  float costs[kNumCandidates][kViews];
  for (int j = 0; j < kNumCandidates; ++j) {
    if (cand[j] >= 0) {
      hyp[j] = PropagatedPlane(f, cand[j], x, y);
    } else {
      hyp[j] = MakePlane(Vec3f{0.f, 0.f, -1.f}, 0.f);
    }
    ViewCosts<kViews>(f, ref, x, y, hyp[j], costs[j]);
  }

  float weights[kViews];
  const uint32_t mask = SelectViews<kViews>(f, pass, x, y, costs, rng, weights);
  float sum_w = 0.f;
#if defined(__CUDA_ARCH__)
#pragma unroll
#endif
  for (int i = 0; i < kViews; ++i) sum_w += weights[i];
  // The prior of this pixel: its seed (every pass) or, in planar passes, its planar prior.
  const Plane* prior = nullptr;
  const bool seeded = pass.seed_sigma > 0.f && f.seeds != nullptr && f.seeds[idx].depth > 0.f;
  if (seeded) {
    prior = &f.seeds[idx];
  } else if (pass.planar && f.priors != nullptr && f.priors[idx].depth > 0.f) {
    prior = &f.priors[idx];
  }

  // The current hypothesis, re-scored with this pass's view weights.
  Plane best = f.planes[idx];
  float best_costs[kViews];
  ViewCosts<kViews>(f, ref, x, y, best, best_costs);
  float best_photo = Aggregate<kViews>(f, best_costs, weights, sum_w);
  float best_score = Score<kViews>(f, pass, x, y, best, best_photo, weights, sum_w, prior, seeded);

  for (int j = 0; j < kNumCandidates; ++j) {
    if (cand[j] < 0) continue;
    const float photo = Aggregate<kViews>(f, costs[j], weights, sum_w);
    const float score = Score<kViews>(f, pass, x, y, hyp[j], photo, weights, sum_w, prior, seeded);
    if (score < best_score) {
      best_score = score;
      best_photo = photo;
      best = hyp[j];
    }
  }

  // Refinement: random, perturbed and mixed hypotheses around the best one. With a prior the
  // "random" hypothesis is drawn around it (depth within 3 sigma, normal within sigma_a), as ACMP
  // does for its planar prior.
  const Vec3f ray = hd::PixelRay(f.K0, static_cast<float>(x), static_cast<float>(y));
  const Vec3f n_now = NormalOf(best);
  const float d_now = best.depth > 0.f ? best.depth : RandomDepth(f, rng);
  float d_rand;
  Vec3f n_rand;
  if (prior != nullptr) {
    const float spread = seeded ? pass.seed_sigma * prior->depth : pass.sigma_depth;
    d_rand = fminf(f.max_depth,
                   fmaxf(f.min_depth, prior->depth + 3.f * spread * (2.f * rng.Uniform() - 1.f)));
    n_rand = PerturbNormal(NormalOf(*prior), ray, pass.sigma_angle, rng);
  } else {
    d_rand = RandomDepth(f, rng);
    n_rand = RandomNormal(ray, rng);
  }
  const float d_pert =
      fminf(f.max_depth,
            fmaxf(f.min_depth, d_now * (1.f + pass.perturbation * (2.f * rng.Uniform() - 1.f))));
  const Vec3f n_pert = PerturbNormal(n_now, ray, pass.perturbation * hd::kPi, rng);
  const Plane refine[kNumRefinements] = {MakePlane(n_rand, d_rand), MakePlane(n_pert, d_pert),
                                         MakePlane(n_pert, d_now), MakePlane(n_now, d_pert),
                                         MakePlane(n_rand, d_now)};
  // The ground plane, where the pixel's ray meets it: one more hypothesis scored like the others.
  const float d_ground = GroundDepth(f, ray);
  const int num_tries = d_ground > 0.f ? kNumRefinements + 1 : kNumRefinements;
  for (int j = 0; j < num_tries; ++j) {
    const Plane h = j < kNumRefinements ? refine[j] : MakePlane(f.ground_normal, d_ground);
    float c[kViews];
    ViewCosts<kViews>(f, ref, x, y, h, c);
    const float photo = Aggregate<kViews>(f, c, weights, sum_w);
    const float score = Score<kViews>(f, pass, x, y, h, photo, weights, sum_w, prior, seeded);
    if (score < best_score) {
      best_score = score;
      best_photo = photo;
      best = h;
    }
  }
  f.planes[idx] = best;
  f.costs[idx] = best_photo;
  f.views[idx] = mask;
}

// ---------------------------------------------------------------------------------------------------
// Initialization and per-pixel utilities
// ---------------------------------------------------------------------------------------------------

// The cost of the pixel's current hypothesis without a view-selection history: the mean of the best
// ceil(K / 2) per-view costs, which also become the pixel's selected views.
template <int kViews, class Patch>
UMVS_HD void InitializeCost(const FrameView& f, int x, int y, Patch& ref) {
  const int idx = y * f.K0.width + x;
  if (f.ref_mask != nullptr && f.ref_mask[idx] == 0) {
    f.costs[idx] = kMaxCost;
    f.views[idx] = 0u;
    return;
  }
  BuildRefPatch(f, x, y, ref);
  float c[kViews];
  ViewCosts<kViews>(f, ref, x, y, f.planes[idx], c);
  const int top = (f.num_sources + 1) / 2;
  uint32_t mask = 0;
  float sum = 0.f;
  for (int k = 0; k < top; ++k) {
    int best = -1;
    for (int i = 0; i < f.num_sources; ++i) {
      if ((mask >> i) & 1u) continue;
      if (best < 0 || c[i] < c[best]) best = i;
    }
    mask |= 1u << best;
    sum += c[best];
  }
  f.costs[idx] = top > 0 ? sum / top : kMaxCost;
  f.views[idx] = mask;
}

// Random hypothesis for pixel (x, y) (step distinguishes it from the passes' draws).
UMVS_HD Plane RandomPlane(const FrameView& f, int x, int y, uint32_t step) {
  hd::RandomStream rng(f.key0, f.key1, static_cast<uint32_t>(y * f.K0.width + x), step);
  const Vec3f ray = hd::PixelRay(f.K0, static_cast<float>(x), static_cast<float>(y));
  const float d = RandomDepth(f, rng);
  return MakePlane(RandomNormal(ray, rng), d);
}

// A seeded hypothesis with Gaussian noise: depth * (1 + depth_sigma N(0,1)), normal rotated by
// angle_sigma-scale random angles; an invalid normal (zero or facing away) is replaced by a random
// one.
UMVS_HD Plane PerturbedSeed(const FrameView& f, int x, int y, uint32_t step, Vec3f n, float depth,
                            float depth_sigma, float angle_sigma) {
  hd::RandomStream rng(f.key0, f.key1, static_cast<uint32_t>(y * f.K0.width + x), step);
  const Vec3f ray = hd::PixelRay(f.K0, static_cast<float>(x), static_cast<float>(y));
  const float d =
      fminf(f.max_depth, fmaxf(f.min_depth, depth * (1.f + depth_sigma * rng.Normal())));
  if (!(hd::Dot(n, n) > 0.5f) || hd::Dot(n, ray) >= 0.f) n = RandomNormal(ray, rng);
  const Vec3f a{angle_sigma * rng.Normal(), angle_sigma * rng.Normal(), angle_sigma * rng.Normal()};
  const Vec3f p = hd::Normalized(n + hd::Cross(a, n));
  return MakePlane(hd::Dot(p, ray) < 0.f ? p : n, d);
}

// ACMP: a pixel whose hypothesis is still unreliable (cost >= threshold) restarts from its prior
// plane
// (`priors`: the planar priors or the seeds).
UMVS_HD bool AdoptPrior(const FrameView& f, const Plane* priors, int x, int y, float threshold) {
  const int idx = y * f.K0.width + x;
  if (priors == nullptr || !(priors[idx].depth > 0.f)) return false;
  if (f.ref_mask != nullptr && f.ref_mask[idx] == 0) return false;
  if (f.costs[idx] < threshold) return false;
  f.planes[idx] = priors[idx];
  return true;
}

}  // namespace urbanmvs::mvs::impl
