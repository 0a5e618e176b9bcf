#include "urbanmvs/sensors/stereo_depth.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

#include "urbanmvs/core/error.h"
#include "urbanmvs/core/log.h"
#include "urbanmvs/core/options.h"

namespace urbanmvs::sensors {

bool StereoOptions::Check(std::string* error) const {
  URBANMVS_CHECK_OPTION_GT(min_depth, 0.0);
  URBANMVS_CHECK_OPTION(max_depth > min_depth, max_depth, "must be > min_depth");
  URBANMVS_CHECK_OPTION(block_size >= 1 && block_size <= 11 && block_size % 2 == 1, block_size,
                        "must be odd and in [1, 11]");
  URBANMVS_CHECK_OPTION(uniqueness_ratio >= 0 && uniqueness_ratio <= 100, uniqueness_ratio,
                        "must be in [0, 100]");
  URBANMVS_CHECK_OPTION_GE(speckle_window, 0);
  URBANMVS_CHECK_OPTION_GE(speckle_range, 1);
  URBANMVS_CHECK_OPTION_GT(max_lr_difference, 0.0);
  return true;
}

namespace {

cv::Mat GreyMat(const Frame& frame) {
  const ImageU8 grey = ToGrey(frame.image);
  cv::Mat m(grey.height(), grey.width(), CV_8UC1);
  for (int y = 0; y < grey.height(); ++y)
    std::copy(grey.row(y), grey.row(y) + grey.width(), m.ptr<uint8_t>(y));
  return m;
}

// The baseline of a rectified rig, or an InputError naming what is off.
double RigBaseline(const Frame& left, const Frame& right) {
  const PinholeCamera& a = left.camera;
  const PinholeCamera& b = right.camera;
  if (a.width != b.width || a.height != b.height || std::abs(a.fx - b.fx) > 1e-3 ||
      std::abs(a.fy - b.fy) > 1e-3 || std::abs(a.cx - b.cx) > 1e-3 ||
      std::abs(a.cy - b.cy) > 1e-3) {
    throw InputError(right.name,
                     "the right camera's intrinsics differ from the left's: not a rectified pair");
  }
  const Pose T_left_right = left.T_world_camera.inverse() * right.T_world_camera;
  const double angle = Eigen::AngleAxisd(T_left_right.linear()).angle();
  const Eigen::Vector3d t = T_left_right.translation();
  if (angle > 1e-3 || !(t.x() > 0) || std::hypot(t.y(), t.z()) > 0.01 * t.x()) {
    throw InputError(right.name,
                     StrCat("not a rectified pair with the right camera on the left's +x axis (",
                            "offset ", t.x(), ", ", t.y(), ", ", t.z(), " m, rotation ",
                            angle * 180 / 3.14159265358979, " deg)"));
  }
  return t.x();
}

}  // namespace

StereoDepth ComputeStereoDepth(const Frame& left, const Frame& right,
                               const StereoOptions& options) {
  if (std::string error; !options.Check(&error))
    throw std::invalid_argument("StereoOptions: " + error);
  if (left.image.empty()) throw InputError(left.name, "left frame has no image");
  if (right.image.empty()) throw InputError(right.name, "right frame has no image");
  if (!left.image.SameShape(right.image)) {
    throw InputError(right.name, "right image size differs from the left image's");
  }
  StereoDepth out;
  out.baseline = RigBaseline(left, right);
  const PinholeCamera& camera = left.camera;
  const int w = camera.width, h = camera.height;
  const int max_disparities = std::max(16, (w - 16) / 16 * 16);
  const double needed = camera.fx * out.baseline / options.min_depth;
  out.num_disparities =
      std::clamp(static_cast<int>(std::ceil(needed / 16.0)) * 16, 16, max_disparities);

  const int bs = options.block_size;
  cv::Ptr<cv::StereoSGBM> sgbm = cv::StereoSGBM::create(
      0, out.num_disparities, bs, 8 * bs * bs, 32 * bs * bs, -1, 63, options.uniqueness_ratio,
      options.speckle_window, options.speckle_range,
      options.full_dp ? cv::StereoSGBM::MODE_HH : cv::StereoSGBM::MODE_SGBM);
  const cv::Mat l = GreyMat(left), r = GreyMat(right);
  cv::Mat disp_left, disp_right_flipped, lf, rf;
  sgbm->compute(l, r, disp_left);
  // The right image's disparities: the mirrored pair swaps roles (a right pixel x matches left x +
  // d).
  cv::flip(l, lf, 1);
  cv::flip(r, rf, 1);
  sgbm->compute(rf, lf, disp_right_flipped);

  out.depth = ImageF(w, h, 1, 0.f);
  out.confidence = ImageF(w, h, 1, 0.f);
  out.disparity = ImageF(w, h, 1, 0.f);
  for (int y = 0; y < h; ++y) {
    const int16_t* dl_row = disp_left.ptr<int16_t>(y);
    const int16_t* dr_row = disp_right_flipped.ptr<int16_t>(y);
    for (int x = 0; x < w; ++x) {
      if (dl_row[x] <= 0) continue;
      const float dl = dl_row[x] / 16.f;
      out.disparity(x, y) = dl;
      const int xr = static_cast<int>(std::floor(x - dl + 0.5f));
      const float dr = xr >= 0 && xr < w ? dr_row[w - 1 - xr] / 16.f : -1.f;
      const float diff = std::abs(dl - dr);
      if (!(dr > 0) || diff > options.max_lr_difference) {
        ++out.num_lr_rejected;
        continue;
      }
      const double z = camera.fx * out.baseline / dl;
      if (!(z >= options.min_depth && z <= options.max_depth)) continue;
      out.depth(x, y) = static_cast<float>(z);
      out.confidence(x, y) = static_cast<float>(1.0 - 0.5 * diff / options.max_lr_difference);
    }
  }
  return out;
}

}  // namespace urbanmvs::sensors
