// The seed study's figure, drawn with OpenCV's raster primitives: two panels (RMSE, Abs Rel)
// against the number of seeds per frame on a log axis, the unseeded baseline at a tick labelled
// "0".
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "urbanmvs/io/image_io.h"
#include "urbanmvs/studies/seed_study.h"

namespace urbanmvs::studies {
namespace {

// Colours are RGB (the Mat is copied channel for channel into an RGB ImageU8).
const cv::Scalar kColors[] = {{31, 119, 180},  {255, 127, 14}, {44, 160, 44},   {214, 39, 40},
                              {148, 103, 189}, {140, 86, 75},  {227, 119, 194}, {127, 127, 127}};
const cv::Scalar kBlack(0, 0, 0), kGrey(200, 200, 200), kBaseline(90, 90, 90);
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;

struct Series {
  std::string provider;
  std::string method;
  double noise = 0;
  int color = 0;
  int style = 0;                                               // 0 solid, 1 dashed, 2 dotted
  std::vector<std::pair<double, const SeedStudyRun*>> points;  // x = seeds per frame
};

std::string Format(double v) {
  char text[32];
  if (v != 0 && (std::abs(v) < 0.01 || std::abs(v) >= 1e4)) {
    std::snprintf(text, sizeof(text), "%.0e", v);
  } else {
    std::snprintf(text, sizeof(text), "%.3g", v);
  }
  return text;
}

// A "nice" tick step (1, 2 or 5 times a power of ten) giving about `ticks` ticks over [0, range].
double NiceStep(double range, int ticks) {
  const double raw = range / ticks;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    if (m * p >= raw) return m * p;
  }
  return 10 * p;
}

void StyledLine(cv::Mat& img, cv::Point2d a, cv::Point2d b, const cv::Scalar& color, int style) {
  if (style == 0) {
    cv::line(img, a, b, color, 2, cv::LINE_AA);
    return;
  }
  const double len = std::hypot(b.x - a.x, b.y - a.y);
  const double on = style == 1 ? 9 : 3, off = style == 1 ? 6 : 5;
  for (double t = 0; t < len; t += on + off) {
    const double t1 = std::min(len, t + on);
    cv::line(img, a + (b - a) * (t / len), a + (b - a) * (t1 / len), color, 2, cv::LINE_AA);
  }
}

void CenteredText(cv::Mat& img, const std::string& text, cv::Point at, double scale,
                  const cv::Scalar& color, int thickness = 1) {
  int baseline = 0;
  const cv::Size size = cv::getTextSize(text, kFont, scale, thickness, &baseline);
  cv::putText(img, text, cv::Point(at.x - size.width / 2, at.y + size.height / 2), kFont, scale,
              color, thickness, cv::LINE_AA);
}

void DrawPanel(cv::Mat& img, cv::Rect area, const std::string& title,
               double (*metric)(const SeedStudyRun&), const std::vector<Series>& series,
               const SeedStudyRun* baseline, double log_lo, double log_hi) {
  const int left = area.x + 70, right = area.x + area.width - 20, top = area.y + 40,
            bottom = area.y + area.height - 55;
  // Y range from the data.
  double y_max = 0;
  auto consider = [&](const SeedStudyRun* r) {
    const double v = metric(*r);
    if (std::isfinite(v)) y_max = std::max(y_max, v);
  };
  for (const Series& s : series) {
    for (const auto& p : s.points) consider(p.second);
  }
  if (baseline != nullptr) consider(baseline);
  if (!(y_max > 0)) y_max = 1;
  const double step = NiceStep(y_max * 1.05, 5);
  const double y_top = std::ceil(y_max * 1.05 / step) * step;
  // The baseline sits 0.7 decades left of the first decade.
  const double x_lo = log_lo - 0.7, x_hi = log_hi;
  auto px = [&](double seeds) {
    const double lx = seeds > 0 ? std::log10(seeds) : x_lo;
    return left + (lx - x_lo) / (x_hi - x_lo) * (right - left);
  };
  auto py = [&](double v) { return bottom - v / y_top * (bottom - top); };

  // Grid, ticks and labels.
  for (double v = 0; v <= y_top + 1e-9 * y_top; v += step) {
    const int y = static_cast<int>(std::lround(py(v)));
    cv::line(img, {left, y}, {right, y}, kGrey, 1);
    cv::line(img, {left - 5, y}, {left, y}, kBlack, 1);
    int baseline_px = 0;
    const std::string label = Format(v);
    const cv::Size size = cv::getTextSize(label, kFont, 0.45, 1, &baseline_px);
    cv::putText(img, label, {left - 9 - size.width, y + size.height / 2}, kFont, 0.45, kBlack, 1,
                cv::LINE_AA);
  }
  auto x_tick = [&](double seeds, const std::string& label) {
    const int x = static_cast<int>(std::lround(px(seeds)));
    cv::line(img, {x, top}, {x, bottom}, kGrey, 1);
    cv::line(img, {x, bottom}, {x, bottom + 5}, kBlack, 1);
    CenteredText(img, label, {x, bottom + 17}, 0.45, kBlack);
  };
  x_tick(0, "0");
  for (int d = static_cast<int>(log_lo); d <= static_cast<int>(log_hi); ++d) {
    const double v = std::pow(10.0, d);
    x_tick(v, d < 3 ? Format(v) : (d < 6 ? Format(v / 1e3) + "k" : Format(v / 1e6) + "M"));
  }
  cv::rectangle(img, {left, top}, {right, bottom}, kBlack, 1);
  CenteredText(img, title, {(left + right) / 2, area.y + 20}, 0.6, kBlack, 1);
  CenteredText(img, "input depth values per frame (log scale)", {(left + right) / 2, bottom + 40},
               0.5, kBlack);

  // Data.
  if (baseline != nullptr && std::isfinite(metric(*baseline))) {
    const cv::Point2d b(px(0), py(metric(*baseline)));
    cv::circle(img, b, 5, kBaseline, cv::FILLED, cv::LINE_AA);
  }
  for (const Series& s : series) {
    const cv::Scalar& color = kColors[s.color % 8];
    std::vector<cv::Point2d> pts;
    // PatchMatch's curves start at the unseeded run; the seeds alone have no count-0 point.
    const bool from_baseline =
        baseline != nullptr && s.method != "seeds_only" && std::isfinite(metric(*baseline));
    if (from_baseline) pts.emplace_back(px(0), py(metric(*baseline)));
    for (const auto& p : s.points) {
      if (std::isfinite(metric(*p.second))) pts.emplace_back(px(p.first), py(metric(*p.second)));
    }
    for (size_t i = 1; i < pts.size(); ++i) StyledLine(img, pts[i - 1], pts[i], color, s.style);
    for (size_t i = from_baseline ? 1 : 0; i < pts.size(); ++i) {
      cv::circle(img, pts[i], 4, color, cv::FILLED, cv::LINE_AA);
    }
  }
}

}  // namespace

ImageU8 DrawSeedStudyPlot(const std::vector<SeedStudyRun>& runs, const std::string& caption,
                          int width, int height) {
  if (width < 640 || height < 360) {
    throw std::invalid_argument("DrawSeedStudyPlot: the image must be at least 640 x 360");
  }
  const SeedStudyRun* baseline = nullptr;
  std::vector<Series> series;
  std::map<std::string, int> provider_color;
  std::map<double, int> noise_style;
  for (const SeedStudyRun& r : runs) {
    if (r.provider == "none") {
      baseline = &r;
      continue;
    }
    auto it = std::find_if(series.begin(), series.end(), [&](const Series& s) {
      return s.provider == r.provider && s.method == r.method && s.noise == r.noise_percent;
    });
    if (it == series.end()) {
      Series s;
      s.provider = r.provider;
      s.method = r.method;
      s.noise = r.noise_percent;
      s.color =
          provider_color.emplace(r.provider, static_cast<int>(provider_color.size())).first->second;
      // PatchMatch runs solid (then dotted for a second noise level), the seeds alone dashed.
      const int noise_index =
          noise_style.emplace(r.noise_percent, static_cast<int>(noise_style.size())).first->second;
      s.style = r.method == "seeds_only" ? 1 : (noise_index == 0 ? 0 : 2);
      series.push_back(s);
      it = series.end() - 1;
    }
    it->points.emplace_back(r.mean_samples, &r);
  }
  double lo = 1e300, hi = 0;
  for (Series& s : series) {
    std::sort(s.points.begin(), s.points.end(),
              [](const auto& a, const auto& b) { return a.first < b.first; });
    for (const auto& p : s.points) {
      if (p.first > 0) {
        lo = std::min(lo, p.first);
        hi = std::max(hi, p.first);
      }
    }
  }
  double log_lo = 1, log_hi = 2;
  if (hi > 0) {
    log_lo = std::floor(std::log10(lo));
    log_hi = std::max(log_lo + 1, std::ceil(std::log10(hi)));
  }

  cv::Mat img(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  const int legend_h = 30 + 22 * static_cast<int>((series.size() + (baseline ? 1 : 0) + 3) / 4);
  const int caption_h = caption.empty() ? 0 : 24;
  const int panel_h = height - legend_h - caption_h;
  DrawPanel(
      img, cv::Rect(0, 0, width / 2, panel_h), "RMSE [m] vs number of input depth values",
      [](const SeedStudyRun& r) { return r.metrics.rmse; }, series, baseline, log_lo, log_hi);
  DrawPanel(
      img, cv::Rect(width / 2, 0, width - width / 2, panel_h),
      "Abs Rel vs number of input depth values",
      [](const SeedStudyRun& r) { return r.metrics.abs_rel; }, series, baseline, log_lo, log_hi);

  // Legend: four entries per row under the panels.
  int entry = 0;
  auto legend = [&](const std::string& label, const cv::Scalar& color, int style, bool line) {
    const int col = entry % 4, row = entry / 4;
    const int x = 70 + col * (width - 90) / 4, y = panel_h + 12 + row * 22;
    if (line) StyledLine(img, cv::Point2d(x, y), cv::Point2d(x + 36, y), color, style);
    cv::circle(img, {x + 18, y}, 4, color, cv::FILLED, cv::LINE_AA);
    cv::putText(img, label, {x + 44, y + 5}, kFont, 0.45, kBlack, 1, cv::LINE_AA);
    ++entry;
  };
  if (baseline != nullptr) legend("unseeded (random init)", kBaseline, 0, false);
  for (const Series& s : series) {
    legend(s.provider + (s.method == "seeds_only" ? " alone" : "") + ", noise " + Format(s.noise) +
               "%",
           kColors[s.color % 8], s.style, true);
  }
  if (!caption.empty()) {
    cv::putText(img, caption, {10, height - 8}, kFont, 0.4, cv::Scalar(80, 80, 80), 1, cv::LINE_AA);
  }

  ImageU8 out(width, height, 3);
  for (int y = 0; y < height; ++y)
    std::copy(img.ptr<uint8_t>(y), img.ptr<uint8_t>(y) + 3 * width, out.row(y));
  return out;
}

void WriteSeedStudyPlot(const std::string& path, const std::vector<SeedStudyRun>& runs,
                        const std::string& caption) {
  io::WritePng(path, DrawSeedStudyPlot(runs, caption));
}

}  // namespace urbanmvs::studies
