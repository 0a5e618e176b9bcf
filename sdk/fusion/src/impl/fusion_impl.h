// The per-pixel fusion check, shared by the CPU loop (streaming_fusion.cc) and any CUDA kernel:
// plain inline float math over raw pointers (no Eigen, no allocation), compiled by g++ and nvcc
// alike.
//
// Memory layout of a view: depth is width * height floats (row-major; 0 = no estimate, masked
// pixels are already 0), normal is width * height * 3 floats (camera frame, interleaved), colour is
// width * height * colour_channels bytes (1 = grey, 3 = RGB) or null.
#pragma once

#include "urbanmvs/hd/hd.h"
#include "urbanmvs/hd/reprojection.h"

namespace urbanmvs::fusion::impl {

// The most sources a reference can have (2 * FusionOptions::window_radius).
inline constexpr int kMaxSources = 16;

struct ViewMaps {
  hd::Intrinsics K;
  const float* depth;
  const float* normal;
  const unsigned char* color;
  int color_channels;  // 0 when color is null
};

// A source of the reference: its maps and the transform from the reference camera into it.
struct SourceLink {
  ViewMaps maps;
  hd::Rigid T_src_ref;
};

struct FusionParams {
  int min_views;             // N_min
  float max_reprojection;    // gamma, pixels
  float max_relative_depth;  // epsilon
  float min_normal_cos;      // cos(theta)
};

// The average of the reference point and its consistent source points, in the reference camera.
struct FusedPixel {
  hd::Vec3f point;   // metres
  hd::Vec3f normal;  // unit
  float color[3];    // 0-255; meaningful only if num_colors > 0
  int num_views;     // n + 1 (the reference included)
  int num_colors;    // views that had a colour
};

UMVS_HD void AddColor(const ViewMaps& v, int index, float* sum, int* count) {
  if (v.color == nullptr) return;
  const unsigned char* c = v.color + index * v.color_channels;
  if (v.color_channels >= 3) {
    sum[0] += c[0];
    sum[1] += c[1];
    sum[2] += c[2];
  } else {
    sum[0] += c[0];
    sum[1] += c[0];
    sum[2] += c[0];
  }
  ++*count;
}

UMVS_HD hd::Vec3f NormalAt(const ViewMaps& v, int index) {
  const float* n = v.normal + 3 * index;
  return {n[0], n[1], n[2]};
}

// Checks reference pixel (x, y) against every source. A source is consistent if
// hd::ReprojectionError (the one forward-backward check of the SDK) is below max_reprojection, the
// relative depth difference below max_relative_depth, and the normals differ by less than theta
// (compared in the reference camera, which is the same angle as in the world frame).
// source_pixel[i] receives the index of the consistent pixel of source i (the rounded projection,
// the pixel ReprojectionError read), or -1. Returns the number n of consistent sources; *out is
// filled when n >= min_views.
UMVS_HD int FusePixel(const ViewMaps& ref, const SourceLink* sources, int num_sources,
                      const FusionParams& p, int x, int y, FusedPixel* out, int* source_pixel) {
  const int ref_index = y * ref.K.width + x;
  const float d = ref.depth[ref_index];
  for (int i = 0; i < num_sources; ++i) source_pixel[i] = -1;
  if (!(d > 0.f)) return 0;
  const float fx = static_cast<float>(x), fy = static_cast<float>(y);
  const hd::Vec3f X0 = d * hd::PixelRay(ref.K, fx, fy);
  const hd::Vec3f n0 = NormalAt(ref, ref_index);
  hd::Vec3f point_sum = X0;
  hd::Vec3f normal_sum = n0;
  float color_sum[3] = {0.f, 0.f, 0.f};
  int num_colors = 0;
  int n = 0;
  for (int i = 0; i < num_sources; ++i) {
    const SourceLink& s = sources[i];
    float back_depth = 0.f;
    const float e =
        hd::ReprojectionError(ref.K, s.maps.K, s.T_src_ref, s.maps.depth, fx, fy, d, &back_depth);
    if (!(e >= 0.f && e < p.max_reprojection)) continue;
    if (!(fabsf(back_depth - d) < p.max_relative_depth * d)) continue;
    // The source pixel ReprojectionError read: the same rounding of the same projection.
    const hd::Vec2f ps = hd::ProjectPoint(s.maps.K, hd::Apply(s.T_src_ref, X0));
    const int sx = static_cast<int>(floorf(ps.x + 0.5f));
    const int sy = static_cast<int>(floorf(ps.y + 0.5f));
    const int s_index = sy * s.maps.K.width + sx;
    const hd::Vec3f ns = hd::TransposeTimes(s.T_src_ref.R, NormalAt(s.maps, s_index));
    if (!(hd::Dot(n0, ns) > p.min_normal_cos)) continue;
    const float ds = s.maps.depth[s_index];
    const hd::Vec3f Xs =
        ds * hd::PixelRay(s.maps.K, static_cast<float>(sx), static_cast<float>(sy));
    point_sum = point_sum + hd::ApplyInverse(s.T_src_ref, Xs);
    normal_sum = normal_sum + ns;
    AddColor(s.maps, s_index, color_sum, &num_colors);
    source_pixel[i] = s_index;
    ++n;
  }
  if (n < p.min_views) return n;
  AddColor(ref, ref_index, color_sum, &num_colors);
  const float inv = 1.f / static_cast<float>(n + 1);
  out->point = inv * point_sum;
  out->normal = hd::Normalized(normal_sum);
  const float inv_c = num_colors > 0 ? 1.f / static_cast<float>(num_colors) : 0.f;
  for (int c = 0; c < 3; ++c) out->color[c] = color_sum[c] * inv_c;
  out->num_views = n + 1;
  out->num_colors = num_colors;
  return n;
}

}  // namespace urbanmvs::fusion::impl
