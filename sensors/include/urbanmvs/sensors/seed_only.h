// Seed-only baselines: the depth a sensor gives without any image, the bar a seeded reconstruction
// has to clear (../shared/reference/BASELINES.md, "LiDAR seeds against the LiDAR alone").
#pragma once

#include "urbanmvs/core/camera.h"
#include "urbanmvs/core/image.h"
#include "urbanmvs/core/seeds.h"

namespace urbanmvs::sensors {

// Depth at every pixel of camera.width x camera.height from sparse samples: linear interpolation
// of the samples' depths over their Delaunay triangulation in the image, the nearest sample (by
// image distance) outside the triangles. Samples outside the image or without a finite positive
// depth are ignored; no usable sample gives an all-zero map.
ImageF InterpolateSamples(const SparseDepth& samples, const PinholeCamera& camera);

// `depth` (0 = hole) with every hole set to the depth of the nearest valid pixel. An all-zero map
// stays zero.
ImageF FillNearest(const ImageF& depth);

}  // namespace urbanmvs::sensors
