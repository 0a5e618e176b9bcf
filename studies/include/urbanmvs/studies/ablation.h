// The paper's ablation (its Table II): PatchMatch with its stages switched on one after another,
// every row scored against the frames' own LiDAR (dense and mv-filtered, the evaluation protocol of
// docs/PROTOCOL.md).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "urbanmvs/core/sequence.h"
#include "urbanmvs/eval/sequence_evaluation.h"
#include "urbanmvs/mvs/patch_match_options.h"
#include "urbanmvs/refine/refiner_options.h"
#include "urbanmvs/sensors/seed_provider.h"

namespace urbanmvs::studies {

struct AblationRow {
  std::string name;
  bool ms = false;   // the options' num_scales (else one scale)
  bool kp = false;   // keypoint seeds
  bool gc = false;   // the depth-normal consistency term
  bool ref = false;  // the refiner at every scale
};

// Baseline (ACMP: one scale, planar priors, geometric passes), Baseline + MS + Ref, + MS, + MS +
// KP,
// + MS + KP + GC, Full (MS + KP + GC + Ref).
const std::vector<AblationRow>& PaperAblationRows();

struct AblationResult {
  AblationRow row;
  eval::SequenceEvaluation quality;  // over every frame
  double ms_per_frame = 0;           // PatchMatch's wall clock per reconstructed frame
};

// Runs `rows` on `sequence` (frames with scans) with `base` (the rows switch num_scales,
// depth_normal_consistency and refine) and `refine` for the Ref rows; `keypoints` seeds the KP
// rows. Every row is scored against the 4 temporal neighbours of the protocol. `on_row` sees each
// result as it is done. Throws std::invalid_argument for bad options, InputError for missing scans.
std::vector<AblationResult> RunAblation(
    const Sequence& sequence, const mvs::PatchMatchOptions& base,
    const refine::RefinerOptions& refine, sensors::SeedProvider& keypoints,
    const std::vector<AblationRow>& rows = PaperAblationRows(),
    const std::function<void(const AblationResult&)>& on_row = nullptr);

// The results as a Markdown table (one line per row) and as JSON (dataset and device named).
std::string AblationTableHeader();
std::string AblationTableLine(const AblationResult& result);
std::string AblationJson(const std::vector<AblationResult>& results, const std::string& dataset,
                         const std::string& device);

}  // namespace urbanmvs::studies
