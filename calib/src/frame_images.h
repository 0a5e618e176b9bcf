// Internal: the images of the refinement, one Gaussian scale space per frame (the image at the
// working resolution blurred more and more) with a Ceres bicubic interpolator on every scale, and
// the texture map that picks informative points.
#pragma once

#include <memory>
#include <vector>

#include <ceres/cubic_interpolation.h>

#include "urbanmvs/calib/lidar_camera.h"
#include "urbanmvs/core/camera.h"
#include "urbanmvs/core/image.h"
#include "urbanmvs/core/sequence.h"

namespace urbanmvs::calib::internal {

using Grid = ceres::Grid2D<float, 1>;
using Interpolator = ceres::BiCubicInterpolator<Grid>;

// One scale: the blurred grey image (0-255), its camera and the interpolator over it (Grid2D clamps
// samples outside the image to the border).
struct ImageLevel {
  ImageF image;
  PinholeCamera camera;
  std::unique_ptr<Grid> grid;
  std::unique_ptr<Interpolator> interpolator;
};

struct FrameImages {
  // levels[l] is blurred by blur_sigma * 2^l; all share the working resolution (image_level) and
  // its camera. Empty if the frame is unused.
  std::vector<ImageLevel> levels;
  // Texture of the finest scale: the root of the squared gradient magnitude averaged by a Gaussian
  // of LidarCameraOptions::texture_window pixels (grey levels per pixel). Smooth on the scale by
  // which the extrinsic moves the points, so that picking points on it does not prefer the exact
  // pixels they land on now (see point_selection.h).
  ImageF texture;
  bool empty() const { return levels.empty(); }
};

// The images a scan's points are compared in are "views": view v < seq.size() is frame v
// (Sequence::frames), view seq.size() + i the stereo partner of frame i (Sequence::right_frames).
int NumViews(const Sequence& seq);
const Frame& View(const Sequence& seq, int v);
// T_view_j_view_s: camera coordinates of view s into those of view j.
Pose RelativePose(const Sequence& seq, int j, int s);

// Gaussian blur with `sigma` pixels (separable, the border replicated); sigma 0 copies.
ImageF GaussianBlur(const ImageF& image, double sigma);

// The camera of Downsample2x's image: exactly half the scale (the odd last row or column dropped).
PinholeCamera HalfCamera(const PinholeCamera& camera);

// Scale spaces of the views with needed[v] (NumViews(seq) flags; the others stay empty). Throws
// InputError(seq.source, ...) for a needed view without an image.
std::vector<FrameImages> BuildFrameImages(const Sequence& seq, const std::vector<bool>& needed,
                                          const LidarCameraOptions& options);

}  // namespace urbanmvs::calib::internal
