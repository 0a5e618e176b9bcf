// urbanmvs eval PRED GT: depth metrics of predicted depth maps against ground truth
// (docs/PROTOCOL.md protocol).
#include <filesystem>
#include <iostream>
#include <string>
#include <system_error>

#include "args.h"
#include "urbanmvs/core/error.h"
#include "urbanmvs/eval/depth_preview.h"
#include "urbanmvs/eval/evaluate_depth.h"
#include "urbanmvs/eval/metrics_report.h"

namespace urbanmvs::cli {

namespace {

constexpr const char* kUsage =
    R"(usage: urbanmvs eval PRED GT [--json OUT.json] [--max-depth 80] [--min-depth 0.001]
                     [--preview DIR]

Depth metrics of predictions against ground truth, the protocol of docs/PROTOCOL.md: both clamped to
[min-depth, max-depth] metres, errors over the ground-truth pixels that have a prediction (compl = that
fraction), averaged per frame, then over frames.

  PRED   a depth file (16-bit PNG depth*256, COLMAP .bin, PFM) or a folder of them
  GT     the same, matched to PRED by file name up to the first '.' (000010.png ~ 000010.png.geometric.bin),
         or a KITTI odometry folder: ground truth from each predicted frame's Velodyne scan (nearest point
         per pixel in (0.1, 80] m, 7x7 occlusion filter, camera 2)

  --json OUT.json    also write the per-frame and mean metrics as JSON
  --max-depth M      upper clamp in metres (default 80)
  --min-depth M      lower clamp in metres (default 0.001)
  --preview DIR      write <frame>_pred.png, <frame>_gt.png and <frame>_error.png (|pred - gt| / gt, 0..20%)
)";

}  // namespace

int RunEval(int argc, char** argv) {
  const Args args(argc, argv, {"json", "max-depth", "min-depth", "preview"});
  if (args.Help()) {
    std::cout << kUsage;
    return 0;
  }
  if (args.Positional().size() != 2) {
    throw UsageError("expected PRED and GT (see --help), got " +
                     std::to_string(args.Positional().size()) + " arguments");
  }
  const std::string pred = args.Positional()[0], gt = args.Positional()[1];

  eval::DepthEvalOptions options;
  options.metrics.max_depth = args.GetDouble("max-depth", options.metrics.max_depth);
  options.metrics.min_depth = args.GetDouble("min-depth", options.metrics.min_depth);
  if (std::string error; !options.Check(&error)) throw UsageError(error);

  const std::string preview_dir = args.Get("preview");
  eval::FrameCallback on_frame;
  if (!preview_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(preview_dir, ec);
    if (ec) throw InputError(preview_dir, "cannot create the folder: " + ec.message());
    // Colours from 1 m (red) to max-depth (blue): nearer than 1 m is rare on streets.
    const double hi = options.metrics.max_depth, lo = hi > 2 ? 1.0 : 0.0;
    on_frame = [&, lo, hi](const std::string& frame, const ImageF& p, const ImageF& g,
                           const eval::DepthMetrics&) {
      eval::WriteDepthPreview(preview_dir + "/" + frame + "_pred.png", p, lo, hi);
      eval::WriteDepthPreview(preview_dir + "/" + frame + "_gt.png", g, lo, hi);
      eval::WriteErrorPreview(preview_dir + "/" + frame + "_error.png", p, g, 0.2);
    };
  }

  int num_unpredicted = 0;
  const eval::MetricsAccumulator metrics =
      eval::EvaluateDepth(pred, gt, options, on_frame, &num_unpredicted);
  std::cout << eval::FormatMetricsTable(metrics);
  if (num_unpredicted > 0) {
    std::cout << "note: " << num_unpredicted << " ground-truth frame(s) of " << gt
              << " have no prediction and were not scored\n";
  }
  if (args.Has("json")) {
    eval::WriteMetricsJson(args.Get("json"), metrics, {pred, gt, options.metrics});
    std::cout << "wrote " << args.Get("json") << "\n";
  }
  return 0;
}

}  // namespace urbanmvs::cli
