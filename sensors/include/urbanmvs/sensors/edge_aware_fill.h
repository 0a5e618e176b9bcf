// Filling the gaps between seed planes with the image's help. Between the planes (triangles that
// span a depth jump, sparse scan lines) a linear interpolation of the seeds mixes the near and the
// far surface; the image usually shows where one ends and the other begins. The known depths (the
// seed planes' pixels and the samples) are spread by an edge-aware smoother, the fast global
// smoother of Min et al. 2014 (OpenCV ximgproc), as a normalized convolution: the smoothed depths
// divided by the smoothed weights, so a gap pixel takes the depths it reaches without crossing an
// intensity edge. Inverse depths are spread, which a plane makes affine in the image.
#pragma once

#include <string>

#include "urbanmvs/core/camera.h"
#include "urbanmvs/core/image.h"
#include "urbanmvs/core/maps.h"
#include "urbanmvs/core/seeds.h"

namespace urbanmvs::sensors {

struct EdgeAwareFillOptions {
  // The smoother's length scale, degrees of view (an angle, so one value suits any resolution: the
  // smoother's weight is (reach in pixels)^2), >= 0; 0 = no image: the gaps keep the linear
  // interpolation.
  double reach_deg = 0.8;
  // Intensity step, grey levels of 0-255, at which spreading across an edge fades, > 0.
  double sigma_color = 6.0;

  bool Check(std::string* error) const;
};

template <class V>
void VisitFields(EdgeAwareFillOptions& o, V& v) {
  v("reach_deg", o.reach_deg);
  v("sigma_color", o.sigma_color);
}

// Depth at every pixel of `image` (grey or RGB, guided by its grey levels; the size of `planes`):
// the plane where planes.valid, elsewhere the spread of the planes' and the samples' depths;
// `linear` (the seeds' interpolation, SeedOnlyDepth) where nothing spreads, and everywhere outside
// the planes when options.reach_deg is 0 or the image is empty (a sequence read without images).
// Throws std::invalid_argument on bad options or sizes.
ImageF EdgeAwareFill(const SeedMap& planes, const SparseDepth& samples, const ImageU8& image,
                     const PinholeCamera& camera, const ImageF& linear,
                     const EdgeAwareFillOptions& options = {});

}  // namespace urbanmvs::sensors
