// A synthetic refiner input with exact ground truth: a slanted background plane and, in front of
// it, a rectangular box face (a second plane) whose outline is a depth step and an intensity edge
// at once. The PatchMatch-like input is the ground truth with relative Gaussian depth noise and
// normal noise on the inliers (cost 0.1-0.4, confidence 0.6-0.9) and outliers (a fraction of the
// pixels: depth uniform in 2-40 m, random normal facing the camera, cost 0.85-0.95).
#pragma once

#include <cstdint>

#include "urbanmvs/core/camera.h"
#include "urbanmvs/core/image.h"
#include "urbanmvs/mvs/level_refiner.h"

namespace urbanmvs::refine::testing {

struct SceneOptions {
  int width = 160, height = 120;
  double depth_noise = 0.02;   // relative, inliers
  double normal_noise = 0.08;  // per component before normalization (about 4.5 degrees)
  double outlier_fraction = 0.1;
  uint32_t seed = 1;
};

struct Scene {
  PinholeCamera camera;
  ImageU8 image;                                       // grey guide
  ImageF gt_depth;                                     // metres
  ImageF gt_normal;                                    // 3 channels
  ImageU8 on_box;                                      // 1 where the box face is seen
  ImageU8 outlier;                                     // 1 where the input is an outlier
  ImageF depth, normal, cost;                          // the noisy input
  int box_x0 = 0, box_x1 = 0, box_y0 = 0, box_y1 = 0;  // the box face covers [x0, x1) x [y0, y1)
};

Scene MakeScene(const SceneOptions& options);

// The hook's view of the scene's input maps (depth range 1-80 m), refined in place.
mvs::LevelMaps LevelMapsOf(Scene& scene);

// Mean |d - d*| / d* over all pixels.
double MeanRelativeError(const ImageF& depth, const ImageF& gt);
// 5x5 median of the depth (the baseline a refiner must beat).
ImageF Median5x5(const ImageF& depth);
// Angle in degrees between two 3-vectors.
double AngleDeg(const float* a, const float* b);

}  // namespace urbanmvs::refine::testing
