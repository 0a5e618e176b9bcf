// Forward-backward reprojection between two depth maps: the check shared by PatchMatch's geometric
// term, the multi-view consistency filter and fusion.
#pragma once

#include "urbanmvs/hd/hd.h"

namespace urbanmvs::hd {

// Forward-backward reprojection error (pixels) of the reference pixel (x, y) at `depth` through
// source view s, whose own depth map is read at the (rounded) projection. -1 if the projection
// leaves the source image or finds no depth there. Shared with fusion's and evaluation's multi-view
// checks. If `back_depth` is given it receives the z-depth, in the reference frame, of the source's
// point.
UMVS_HD float ReprojectionError(const Intrinsics& K0, const Intrinsics& Ks, const Rigid& T_src_ref,
                                const float* src_depth, float x, float y, float depth,
                                float* back_depth = nullptr) {
  const Vec3f X0 = depth * PixelRay(K0, x, y);
  const Vec3f Xs = Apply(T_src_ref, X0);
  if (!(Xs.z > 0.f)) return -1.f;
  const Vec2f ps = ProjectPoint(Ks, Xs);
  const int sx = static_cast<int>(floorf(ps.x + 0.5f)), sy = static_cast<int>(floorf(ps.y + 0.5f));
  if (sx < 0 || sy < 0 || sx >= Ks.width || sy >= Ks.height) return -1.f;
  const float ds = src_depth[sy * Ks.width + sx];
  if (!(ds > 0.f)) return -1.f;
  const Vec3f Xs2 = ds * PixelRay(Ks, static_cast<float>(sx), static_cast<float>(sy));
  const Vec3f X02 = ApplyInverse(T_src_ref, Xs2);
  if (!(X02.z > 0.f)) return -1.f;
  if (back_depth != nullptr) *back_depth = X02.z;
  const Vec2f p0 = ProjectPoint(K0, X02);
  const float ex = p0.x - x, ey = p0.y - y;
  return sqrtf(ex * ex + ey * ey);
}

}  // namespace urbanmvs::hd
