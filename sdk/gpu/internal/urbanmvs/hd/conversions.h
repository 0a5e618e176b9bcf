// Host-only conversions from the core types (Eigen) to the plain structs of the shared per-pixel
// code. Never included by .cu files.
#pragma once

#include "urbanmvs/core/camera.h"
#include "urbanmvs/core/pose.h"
#include "urbanmvs/hd/hd.h"

namespace urbanmvs::hd {

inline Intrinsics ToIntrinsics(const PinholeCamera& c) {
  return {static_cast<float>(c.fx),
          static_cast<float>(c.fy),
          static_cast<float>(c.cx),
          static_cast<float>(c.cy),
          c.width,
          c.height};
}

inline PinholeCamera ToCamera(const Intrinsics& k) {
  PinholeCamera c;
  c.width = k.width;
  c.height = k.height;
  c.fx = k.fx;
  c.fy = k.fy;
  c.cx = k.cx;
  c.cy = k.cy;
  return c;
}

inline Rigid ToRigid(const Pose& T) {
  Rigid r;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) r.R.m[3 * i + j] = static_cast<float>(T.linear()(i, j));
  }
  r.t = {static_cast<float>(T.translation().x()), static_cast<float>(T.translation().y()),
         static_cast<float>(T.translation().z())};
  return r;
}

}  // namespace urbanmvs::hd
