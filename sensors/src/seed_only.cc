#include "urbanmvs/sensors/seed_only.h"

#include <cmath>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "triangle_raster.h"
#include "urbanmvs/core/delaunay.h"

namespace urbanmvs::sensors {
namespace {

// Every pixel of `depth` that is 0 takes the value of the nearest non-zero pixel (OpenCV's
// Voronoi labelling of the distance transform, 5x5 mask).
void FillFromNearestSite(ImageF* depth) {
  const int w = depth->width(), h = depth->height();
  cv::Mat sites(h, w, CV_8UC1, cv::Scalar(1));
  bool any = false;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      if ((*depth)(x, y) > 0.f) {
        sites.at<uint8_t>(y, x) = 0;
        any = true;
      }
    }
  }
  if (!any) return;
  cv::Mat distance, labels;
  cv::distanceTransform(sites, distance, labels, cv::DIST_L2, cv::DIST_MASK_5,
                        cv::DIST_LABEL_PIXEL);
  std::vector<float> value_of_label(static_cast<size_t>(w) * h + 1, 0.f);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      if (sites.at<uint8_t>(y, x) == 0) value_of_label[labels.at<int>(y, x)] = (*depth)(x, y);
    }
  }
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      if (!((*depth)(x, y) > 0.f)) (*depth)(x, y) = value_of_label[labels.at<int>(y, x)];
    }
  }
}

}  // namespace

ImageF InterpolateSamples(const SparseDepth& samples, const PinholeCamera& camera) {
  const int w = camera.width, h = camera.height;
  std::vector<Eigen::Vector2f> pixels;
  std::vector<float> depths;
  ImageF nearest(w, h, 1, 0.f);  // the samples at their nearest pixel centres (nearer depth wins)
  for (const DepthSample& s : samples) {
    if (!(std::isfinite(s.depth) && s.depth > 0) || !std::isfinite(s.u) || !std::isfinite(s.v))
      continue;
    if (!camera.InImage(s.u, s.v)) continue;
    pixels.emplace_back(s.u, s.v);
    depths.push_back(s.depth);
    const int x = std::min(w - 1, std::max(0, static_cast<int>(std::floor(s.u + 0.5f))));
    const int y = std::min(h - 1, std::max(0, static_cast<int>(std::floor(s.v + 0.5f))));
    float& d = nearest(x, y);
    if (!(d > 0.f) || s.depth < d) d = s.depth;
  }
  FillFromNearestSite(&nearest);
  ImageF out = nearest;
  for (const auto& t : DelaunayTriangulation(pixels)) {
    internal::ForEachPixelInTriangle(
        pixels[t[0]].cast<double>(), pixels[t[1]].cast<double>(), pixels[t[2]].cast<double>(), w, h,
        [&](int x, int y, double l0, double l1, double l2) {
          out(x, y) = static_cast<float>(l0 * depths[t[0]] + l1 * depths[t[1]] + l2 * depths[t[2]]);
        });
  }
  return out;
}

ImageF FillNearest(const ImageF& depth) {
  ImageF out = depth;
  FillFromNearestSite(&out);
  return out;
}

}  // namespace urbanmvs::sensors
