#include "urbanmvs/eval/depth_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "urbanmvs/core/error.h"
#include "urbanmvs/core/log.h"
#include "urbanmvs/core/options.h"

namespace urbanmvs::eval {

bool EvalOptions::Check(std::string* error) const {
  URBANMVS_CHECK_OPTION(std::isfinite(min_depth), min_depth, "must be finite");
  URBANMVS_CHECK_OPTION(std::isfinite(max_depth), max_depth, "must be finite");
  URBANMVS_CHECK_OPTION_GT(min_depth, 0.0);
  URBANMVS_CHECK_OPTION_GT(max_depth, min_depth);
  return true;
}

namespace {

bool IsDepth(float d) { return std::isfinite(d) && d > 0; }

}  // namespace

DepthMetrics ComputeDepthMetrics(const ImageF& pred, const ImageF& gt, const EvalOptions& options,
                                 const ImageU8& mask) {
  if (std::string error; !options.Check(&error)) throw InputError("EvalOptions", error);
  if (pred.channels() != 1 || gt.channels() != 1) {
    throw InputError("depth metrics",
                     StrCat("depth maps must have 1 channel (prediction has ", pred.channels(),
                            ", ground truth ", gt.channels(), ")"));
  }
  if (!pred.SameShape(gt)) {
    throw InputError("depth metrics",
                     StrCat("prediction is ", pred.width(), "x", pred.height(),
                            " but ground truth is ", gt.width(), "x", gt.height()));
  }
  if (!mask.empty() && (!mask.SameShape(gt) || mask.channels() != 1)) {
    throw InputError("depth metrics",
                     StrCat("mask is ", mask.width(), "x", mask.height(), "x", mask.channels(),
                            " but ground truth is ", gt.width(), "x", gt.height(), "x1"));
  }

  // Sums in double: a KITTI frame has ~20k pixels, a dense GT up to 450k.
  double sum_abs_rel = 0, sum_sq_rel = 0, sum_sq = 0, sum_sq_log = 0;
  size_t n1 = 0, n2 = 0, n3 = 0;
  DepthMetrics m;
  const float* p = pred.data();
  const float* g = gt.data();
  for (size_t i = 0; i < gt.num_pixels(); ++i) {
    if (!IsDepth(g[i]) || (!mask.empty() && mask.data()[i] == 0)) continue;
    ++m.num_gt;
    if (!IsDepth(p[i])) continue;
    ++m.num_evaluated;
    const double d = std::clamp<double>(p[i], options.min_depth, options.max_depth);
    const double t = std::clamp<double>(g[i], options.min_depth, options.max_depth);
    const double diff = d - t;
    sum_abs_rel += std::abs(diff) / t;
    sum_sq_rel += diff * diff / t;
    sum_sq += diff * diff;
    const double log_diff = std::log(d) - std::log(t);
    sum_sq_log += log_diff * log_diff;
    const double ratio = std::max(d / t, t / d);
    n1 += ratio < 1.25;
    n2 += ratio < 1.25 * 1.25;
    n3 += ratio < 1.25 * 1.25 * 1.25;
  }

  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  m.completeness = m.num_gt > 0 ? static_cast<double>(m.num_evaluated) / m.num_gt : kNaN;
  if (m.num_evaluated == 0) {
    m.abs_rel = m.sq_rel = m.rmse = m.rmse_log = m.delta1 = m.delta2 = m.delta3 = kNaN;
    return m;
  }
  const double n = static_cast<double>(m.num_evaluated);
  m.abs_rel = sum_abs_rel / n;
  m.sq_rel = sum_sq_rel / n;
  m.rmse = std::sqrt(sum_sq / n);
  m.rmse_log = std::sqrt(sum_sq_log / n);
  m.delta1 = n1 / n;
  m.delta2 = n2 / n;
  m.delta3 = n3 / n;
  return m;
}

}  // namespace urbanmvs::eval
