#include "frame_view_builder.h"

#include <cmath>

namespace urbanmvs::mvs::internal {

impl::FrameView BuildFrameView(const LevelTask& task, const FrameViewParts& parts) {
  impl::FrameView v;
  v.ref = {parts.ref_image, task.K.width, task.K.height, parts.ref_pitch, parts.ref_texture};
  v.ref_mask = parts.ref_mask;
  v.K0 = task.K;
  v.num_sources = static_cast<int>(task.sources.size());
  for (int i = 0; i < v.num_sources; ++i) {
    const SourceLink& s = task.sources[i];
    impl::SourceView& sv = v.src[i];
    impl::SetSourceGeometry(sv, task.K, s.K, s.T_src_ref);
    sv.image = {parts.sources[i].image,
                s.K.width,
                s.K.height,
                parts.sources[i].pitch,
                parts.sources[i].texture,
                parts.sources[i].values};
    sv.mask = parts.sources[i].mask;
    sv.depth = parts.sources[i].depth;
  }
  v.planes = parts.planes;
  v.costs = parts.costs;
  v.views = parts.views;
  v.priors = parts.priors;
  v.seeds = parts.seeds;
  v.ground_normal = task.ground_normal;
  v.ground_height = task.ground_height;
  v.ground_floor = task.ground_floor;
  v.min_depth = task.min_depth;
  v.max_depth = task.max_depth;
  v.cost = task.cost;
  v.key0 = task.key0;
  v.key1 = task.key1;
  return v;
}

DepthNormalMaps ToMaps(const LevelTask& task, const impl::Plane* planes, const float* costs,
                       const uint32_t* views, const uint8_t* mask) {
  const int w = task.K.width, h = task.K.height;
  DepthNormalMaps m = DepthNormalMaps::Allocate(w, h);
  for (int i = 0; i < w * h; ++i) {
    const impl::Plane& p = planes[i];
    const bool valid = (mask == nullptr || mask[i] != 0) && p.depth >= task.min_depth &&
                       p.depth <= task.max_depth && std::isfinite(p.depth);
    m.depth.data()[i] = valid ? p.depth : 0.f;
    m.normal.data()[3 * i] = p.nx;
    m.normal.data()[3 * i + 1] = p.ny;
    m.normal.data()[3 * i + 2] = p.nz;
    m.cost.data()[i] = costs[i];
    m.confidence.data()[i] = valid ? std::min(1.f, std::max(0.f, 1.f - costs[i])) : 0.f;
    m.selected_views.data()[i] = views[i];
  }
  return m;
}

void FromMaps(const DepthNormalMaps& maps, impl::Plane* planes) {
  const size_t n = maps.depth.num_pixels();
  for (size_t i = 0; i < n; ++i) {
    const float d = maps.depth.data()[i];
    if (!(d > 0.f) || !std::isfinite(d)) continue;
    hd::Vec3f nrm{maps.normal.data()[3 * i], maps.normal.data()[3 * i + 1],
                  maps.normal.data()[3 * i + 2]};
    nrm = hd::Normalized(nrm);
    planes[i] = impl::MakePlane(nrm, d);
  }
}

}  // namespace urbanmvs::mvs::internal
