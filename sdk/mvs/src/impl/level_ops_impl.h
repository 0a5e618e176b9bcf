// Per-pixel operations between the PatchMatch passes of a pyramid level, shared by both backends:
// initialization, joint bilateral upsampling from the coarser level (ACMM), the detail restorer,
// support points for the planar priors, and the conversion of hypotheses to output maps.
#pragma once

#include "impl/patch_match_impl.h"

namespace urbanmvs::mvs::impl {

// Seeds at one level: depth 0 = no seed. Normals in the camera frame (zero = unknown).
struct SeedView {
  const float* depth = nullptr;
  const float* normal = nullptr;  // 3 floats per pixel
  float depth_sigma = 0.02f;      // relative Gaussian perturbation of seeded depths
  float angle_sigma = 0.05f;      // radians, Gaussian perturbation of seeded normals
};

// Initial hypothesis of pixel (x, y): the (perturbed) seed if there is one, else random.
UMVS_HD void InitializePixel(const FrameView& f, const SeedView& seeds, int x, int y,
                             uint32_t step) {
  const int idx = y * f.K0.width + x;
  const float d = seeds.depth != nullptr ? seeds.depth[idx] : 0.f;
  if (d > 0.f) {
    const Vec3f n{seeds.normal[3 * idx], seeds.normal[3 * idx + 1], seeds.normal[3 * idx + 2]};
    f.planes[idx] = PerturbedSeed(f, x, y, step, n, d, seeds.depth_sigma, seeds.angle_sigma);
  } else {
    f.planes[idx] = RandomPlane(f, x, y, step);
  }
}

// Joint bilateral upsampling of plane hypotheses (ACMM): the fine pixel (x, y) averages the planes
// of the coarse pixels around its position, each evaluated along the fine pixel's ray, weighted by
// spatial distance (coarse pixels) and by the fine image's intensity difference between (x, y) and
// the coarse pixel's centre.
struct UpsampleParams {
  const Plane* coarse = nullptr;
  Intrinsics Kc;               // coarse level
  float sigma_spatial = 0.5f;  // coarse pixels
  float sigma_range = 25.5f;   // intensity 0..255
  int radius = 2;              // coarse pixels
};

UMVS_HD Plane UpsamplePixel(const FrameView& fine, const UpsampleParams& up, int x, int y) {
  // Fine pixel centre x maps to coarse (x - 0.5) / 2 (PinholeCamera::Downsampled()).
  const float cu = (x - 0.5f) * 0.5f, cv = (y - 0.5f) * 0.5f;
  const int cx0 = static_cast<int>(floorf(cu + 0.5f)), cy0 = static_cast<int>(floorf(cv + 0.5f));
  const float ip = fine.ref.At(x, y);
  const Vec3f ray_p = hd::PixelRay(fine.K0, static_cast<float>(x), static_cast<float>(y));
  const float inv_s = 1.f / (2.f * up.sigma_spatial * up.sigma_spatial);
  const float inv_r = 1.f / (2.f * up.sigma_range * up.sigma_range);
  float sw = 0.f, sd = 0.f;
  Vec3f sn{0.f, 0.f, 0.f};
  float best_w = -1.f;
  Plane nearest = MakePlane(Vec3f{0.f, 0.f, -1.f}, 0.f);
  for (int dy = -up.radius; dy <= up.radius; ++dy) {
    for (int dx = -up.radius; dx <= up.radius; ++dx) {
      const int qx = cx0 + dx, qy = cy0 + dy;
      if (qx < 0 || qy < 0 || qx >= up.Kc.width || qy >= up.Kc.height) continue;
      const Plane pq = up.coarse[qy * up.Kc.width + qx];
      if (!(pq.depth > 0.f)) continue;
      // The coarse pixel's centre in fine coordinates.
      const float fx = 2.f * qx + 0.5f, fy = 2.f * qy + 0.5f;
      const float ds = (qx - cu) * (qx - cu) + (qy - cv) * (qy - cv);
      const float di = fine.ref.Bilinear(fx, fy) - ip;
      const float w = hd::Exp(-ds * inv_s - di * di * inv_r);
      const Vec3f n = NormalOf(pq);
      const Vec3f ray_q = hd::PixelRay(up.Kc, static_cast<float>(qx), static_cast<float>(qy));
      float d = PlaneDepthAt(n, pq.depth, ray_q, ray_p);
      // A plane seen at a grazing angle can put the fine pixel far away: keep the coarse depth
      // then.
      if (!(d > 0.f) || d > 2.f * pq.depth || d < 0.5f * pq.depth) d = pq.depth;
      sw += w;
      sd += w * d;
      sn = sn + w * n;
      if (w > best_w) {
        best_w = w;
        nearest = pq;
      }
    }
  }
  if (!(sw > 1e-12f)) return nearest;
  Vec3f n = hd::Normalized(sn);
  if (hd::Dot(n, ray_p) >= 0.f) n = NormalOf(nearest);
  return MakePlane(n, sd / sw);
}

// ACMM's detail restorer: the fine level keeps its new hypothesis only where it lowered the
// photometric cost by `margin` below the upsampled hypothesis' cost; elsewhere the coarse solution
// is restored.
UMVS_HD void RestoreDetail(const FrameView& f, const Plane* upsampled, const float* upsampled_cost,
                           float margin, int idx) {
  if (!(f.costs[idx] < upsampled_cost[idx] - margin)) {
    f.planes[idx] = upsampled[idx];
    f.costs[idx] = upsampled_cost[idx];
  }
}

// A support point of the planar priors: the lowest-cost pixel of a cell, if its cost is below
// threshold.
struct SupportPoint {
  int x, y;
  float depth;
};

UMVS_HD bool CellSupportPoint(const FrameView& f, int cell_x, int cell_y, int cell, float threshold,
                              SupportPoint* out) {
  float best = threshold;
  int bx = -1, by = -1;
  for (int y = cell_y * cell; y < (cell_y + 1) * cell && y < f.K0.height; ++y) {
    for (int x = cell_x * cell; x < (cell_x + 1) * cell && x < f.K0.width; ++x) {
      const int idx = y * f.K0.width + x;
      if (f.costs[idx] < best && f.planes[idx].depth > 0.f) {
        best = f.costs[idx];
        bx = x;
        by = y;
      }
    }
  }
  if (bx < 0) return false;
  *out = {bx, by, f.planes[by * f.K0.width + bx].depth};
  return true;
}

}  // namespace urbanmvs::mvs::impl
