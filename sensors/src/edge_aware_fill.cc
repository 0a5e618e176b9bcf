#include "urbanmvs/sensors/edge_aware_fill.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/ximgproc/edge_filter.hpp>

#include "urbanmvs/core/log.h"

namespace urbanmvs::sensors {

bool EdgeAwareFillOptions::Check(std::string* error) const {
  if (!(reach_deg >= 0 && reach_deg <= 90)) {
    if (error) *error = StrCat("reach_deg: must be in [0, 90] (is ", reach_deg, ")");
    return false;
  }
  if (!(sigma_color > 0 && std::isfinite(sigma_color))) {
    if (error) *error = StrCat("sigma_color: must be finite and > 0 (is ", sigma_color, ")");
    return false;
  }
  return true;
}

ImageF EdgeAwareFill(const SeedMap& planes, const SparseDepth& samples, const ImageU8& image,
                     const PinholeCamera& camera, const ImageF& linear,
                     const EdgeAwareFillOptions& options) {
  if (std::string error; !options.Check(&error))
    throw std::invalid_argument("EdgeAwareFillOptions: " + error);
  const int w = linear.width(), h = linear.height();
  if (planes.empty() || !planes.depth.SameShape(w, h) ||
      (!image.empty() && !image.SameShape(w, h))) {
    throw std::invalid_argument(StrCat("EdgeAwareFill: the seed planes (", planes.depth.width(),
                                       "x", planes.depth.height(), ") and the image (",
                                       image.width(), "x", image.height(),
                                       ") must have the interpolation's size (", w, "x", h, ")"));
  }
  ImageF out = linear;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (planes.valid(x, y) != 0 && planes.depth(x, y) > 0.f) out(x, y) = planes.depth(x, y);
  const double reach_px = options.reach_deg * M_PI / 180.0 * camera.fx;
  if (!(reach_px > 0) || image.empty()) return out;
  cv::Mat guide(h, w, CV_8UC1);
  // Channel 0: inverse depth times weight; channel 1: the weight (1 at a known depth).
  cv::Mat known(h, w, CV_32FC2, cv::Scalar(0, 0));
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      int grey = 0;
      for (int c = 0; c < image.channels(); ++c) grey += image(x, y, c);
      guide.at<uint8_t>(y, x) = static_cast<uint8_t>(grey / image.channels());
    }
  }
  for (const DepthSample& s : samples) {
    if (!(std::isfinite(s.depth) && s.depth > 0) || !camera.InImage(s.u, s.v)) continue;
    const int x = std::min(w - 1, std::max(0, static_cast<int>(std::floor(s.u + 0.5f))));
    const int y = std::min(h - 1, std::max(0, static_cast<int>(std::floor(s.v + 0.5f))));
    known.at<cv::Vec2f>(y, x) = cv::Vec2f(1.f / s.depth, 1.f);
  }
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      if (planes.valid(x, y) != 0 && planes.depth(x, y) > 0.f)
        known.at<cv::Vec2f>(y, x) = cv::Vec2f(1.f / planes.depth(x, y), 1.f);
    }
  }
  cv::Mat spread;
  cv::ximgproc::fastGlobalSmootherFilter(guide, known, spread, reach_px * reach_px,
                                         options.sigma_color);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      if (planes.valid(x, y) != 0 && planes.depth(x, y) > 0.f) continue;
      const cv::Vec2f v = spread.at<cv::Vec2f>(y, x);
      // A weight this small means no known depth reaches the pixel: keep the interpolation.
      if (v[1] > 1e-6f && v[0] > 0.f) out(x, y) = v[1] / v[0];
    }
  }
  return out;
}

}  // namespace urbanmvs::sensors
