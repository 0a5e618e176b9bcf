#include "urbanmvs/mvs/source_views.h"

#include <cstdlib>

namespace urbanmvs::mvs {

std::vector<SourceSelection> SelectSourceViews(const std::vector<Pose>& poses,
                                               const PatchMatchOptions& options) {
  const int n = static_cast<int>(poses.size());
  std::vector<SourceSelection> out(n);
  for (int i = 0; i < n; ++i) {
    // Candidates nearest in time first; at equal distance the earlier frame first (i-1, i+1, i-2, ...).
    // Near the ends of the sequence the search continues on the side that has frames.
    for (int d = 1; d <= options.max_source_offset; ++d) {
      for (int j : {i - d, i + d}) {
        if (j < 0 || j >= n || static_cast<int>(out[i].sources.size()) >= options.num_sources) continue;
        const double baseline = (poses[j].translation() - poses[i].translation()).norm();
        if (baseline < options.min_baseline) {
          out[i].skipped_stopped.push_back(j);
          continue;
        }
        out[i].sources.push_back(j);
      }
    }
  }
  return out;
}

}  // namespace urbanmvs::mvs
