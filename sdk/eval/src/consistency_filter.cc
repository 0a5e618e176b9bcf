#include "urbanmvs/eval/consistency_filter.h"

#include <cmath>
#include <stdexcept>

#include "urbanmvs/core/options.h"
#include "urbanmvs/core/parallel.h"
#include "urbanmvs/hd/conversions.h"
#include "urbanmvs/hd/reprojection.h"

namespace urbanmvs::eval {

bool ConsistencyOptions::Check(std::string* error) const {
  URBANMVS_CHECK_OPTION_GE(min_views, 1);
  URBANMVS_CHECK_OPTION_GT(max_reprojection, 0.f);
  URBANMVS_CHECK_OPTION_GT(max_relative_depth, 0.f);
  return true;
}

ImageF FilterConsistentDepth(const DepthView& ref, const std::vector<DepthView>& sources,
                             const ConsistencyOptions& options, ImageU8* num_consistent) {
  std::string error;
  if (!options.Check(&error)) throw std::invalid_argument("ConsistencyOptions: " + error);
  const ImageF& depth = *ref.depth;
  const hd::Intrinsics K0 = hd::ToIntrinsics(ref.camera);
  std::vector<hd::Intrinsics> Ks;
  std::vector<hd::Rigid> Ts;
  for (const DepthView& s : sources) {
    if (!s.depth->SameShape(s.camera.width, s.camera.height)) {
      throw std::invalid_argument(
          "FilterConsistentDepth: a source depth map does not match its camera");
    }
    Ks.push_back(hd::ToIntrinsics(s.camera));
    Ts.push_back(hd::ToRigid(s.T_world_camera.inverse() * ref.T_world_camera));
  }
  ImageF out(depth.width(), depth.height(), 1, 0.f);
  if (num_consistent != nullptr) *num_consistent = ImageU8(depth.width(), depth.height(), 1, 0);
  ParallelFor(0, depth.height(), [&](int y) {
    for (int x = 0; x < depth.width(); ++x) {
      const float d = depth(x, y);
      if (!(d > 0.f)) continue;
      int n = 0;
      for (size_t i = 0; i < sources.size(); ++i) {
        float back = 0.f;
        const float e =
            hd::ReprojectionError(K0, Ks[i], Ts[i], sources[i].depth->data(), static_cast<float>(x),
                                  static_cast<float>(y), d, &back);
        if (e >= 0.f && e < options.max_reprojection &&
            std::abs(back - d) / d < options.max_relative_depth) {
          ++n;
        }
      }
      if (num_consistent != nullptr) (*num_consistent)(x, y) = static_cast<uint8_t>(n);
      if (n >= options.min_views) out(x, y) = d;
    }
  });
  return out;
}

}  // namespace urbanmvs::eval
