#include "frame_check.h"

#include <cmath>

#include "urbanmvs/core/log.h"
#include "urbanmvs/core/pose.h"

namespace urbanmvs::fusion::internal {
namespace {

// Normals of PatchMatch are normalized in float; anything this far from unit length was damaged.
constexpr float kUnitTolerance = 0.05f;

std::string SizeProblem(const char* what, const Image<float>& image, int channels,
                        const PinholeCamera& camera) {
  if (image.width() != camera.width || image.height() != camera.height) {
    return StrCat(what, " is ", image.width(), "x", image.height(), ", but the camera is ",
                  camera.width, "x", camera.height);
  }
  if (image.channels() != channels) {
    return StrCat(what, " has ", image.channels(), " channels, expected ", channels);
  }
  return "";
}

}  // namespace

std::string FindCorruption(const Frame& frame, const DepthNormalMaps& maps) {
  std::string error;
  if (!frame.camera.Check(&error)) return "camera: " + error;
  if (!IsValidPose(frame.T_world_camera, 1e-4)) {
    return "pose is not a rigid transform (NaN, or a rotation that is not orthonormal)";
  }
  const PinholeCamera& cam = frame.camera;
  if (!frame.image.empty() && (!frame.image.SameShape(cam.width, cam.height) ||
                               (frame.image.channels() != 1 && frame.image.channels() != 3))) {
    return StrCat("image is ", frame.image.width(), "x", frame.image.height(), "x",
                  frame.image.channels(), ", expected ", cam.width, "x", cam.height,
                  " with 1 or 3 channels");
  }
  if (frame.HasMask() &&
      (!frame.mask.SameShape(cam.width, cam.height) || frame.mask.channels() != 1)) {
    return StrCat("mask is ", frame.mask.width(), "x", frame.mask.height(), "x",
                  frame.mask.channels(), ", expected ", cam.width, "x", cam.height, "x1");
  }
  if (maps.depth.empty()) return "";
  if (std::string p = SizeProblem("depth map", maps.depth, 1, cam); !p.empty()) return p;
  if (std::string p = SizeProblem("normal map", maps.normal, 3, cam); !p.empty()) return p;
  if (!maps.cost.empty()) {
    if (std::string p = SizeProblem("cost map", maps.cost, 1, cam); !p.empty()) return p;
  }
  for (int y = 0; y < cam.height; ++y) {
    for (int x = 0; x < cam.width; ++x) {
      const float d = maps.depth(x, y);
      if (std::isnan(d)) return StrCat("depth is NaN at pixel (", x, ", ", y, ")");
      if (std::isinf(d)) return StrCat("depth is infinite at pixel (", x, ", ", y, ")");
      if (d < 0.f) return StrCat("depth is negative (", d, ") at pixel (", x, ", ", y, ")");
      if (d == 0.f) continue;
      const float nx = maps.normal(x, y, 0), ny = maps.normal(x, y, 1), nz = maps.normal(x, y, 2);
      const float length = std::sqrt(nx * nx + ny * ny + nz * nz);
      if (!(std::abs(length - 1.f) <= kUnitTolerance)) {
        return StrCat("normal at pixel (", x, ", ", y, ") is not a unit vector (length ", length,
                      ")");
      }
      if (!maps.cost.empty() && std::isnan(maps.cost(x, y))) {
        return StrCat("cost is NaN at pixel (", x, ", ", y, ")");
      }
    }
  }
  return "";
}

}  // namespace urbanmvs::fusion::internal
