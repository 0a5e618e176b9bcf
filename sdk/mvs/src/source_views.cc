#include "urbanmvs/mvs/source_views.h"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>

#include "urbanmvs/core/log.h"

namespace urbanmvs::mvs {

std::vector<SourceSelection> SelectSourceViews(const std::vector<Pose>& poses,
                                               const PatchMatchOptions& options) {
  const int n = static_cast<int>(poses.size());
  std::vector<SourceSelection> out(n);
  for (int i = 0; i < n; ++i) {
    // Candidates nearest in time first; at equal distance the earlier frame first (i-1, i+1, i-2,
    // ...). Near the ends of the sequence the search continues on the side that has frames.
    for (int d = 1; d <= options.max_source_offset; ++d) {
      for (int j : {i - d, i + d}) {
        if (j < 0 || j >= n || static_cast<int>(out[i].sources.size()) >= options.num_sources)
          continue;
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

int PatchMatchReach(const PatchMatchOptions& options) {
  const int chain =
      options.num_geom_iterations > 0 ? options.num_scales * options.num_geom_iterations : 0;
  return options.max_source_offset * (chain + 1);
}

int PatchMatchChain(const PatchMatchOptions& options) {
  return options.num_geom_iterations > 0 ? options.num_scales * options.num_geom_iterations : 0;
}

std::vector<FrameDependency> PatchMatchDependencies(const std::vector<Pose>& poses,
                                                    const PatchMatchOptions& options) {
  const std::vector<SourceSelection> selection = SelectSourceViews(poses, options);
  std::vector<FrameDependency> out(selection.size());
  for (size_t i = 0; i < selection.size(); ++i) {
    out[i].sources = selection[i].sources;
    // The search stops at the candidate that completes the sources; short of them it saw every
    // frame within max_source_offset.
    const std::vector<int>& s = selection[i].sources;
    out[i].search_radius = static_cast<int>(s.size()) >= options.num_sources
                               ? std::abs(s.back() - static_cast<int>(i))
                               : options.max_source_offset;
  }
  return out;
}

std::pair<int, int> ComputeRange(const std::vector<FrameDependency>& dependencies, int begin,
                                 int end, int chain) {
  const int n = static_cast<int>(dependencies.size());
  if (chain < 0) {
    throw std::invalid_argument(StrCat("ComputeRange: chain is ", chain, ", must be >= 0"));
  }
  if (begin < 0 || end > n || begin > end) {
    throw std::invalid_argument(
        StrCat("ComputeRange: block [", begin, ", ", end, ") is not within the ", n, " frames"));
  }
  for (int i = 0; i < n; ++i) {
    for (int s : dependencies[i].sources) {
      if (s < 0 || s >= n) {
        throw std::invalid_argument(
            StrCat("ComputeRange: source ", s, " of frame ", i, " is outside the ", n, " frames"));
      }
    }
  }
  if (begin == end) return {begin, end};
  // [lo, hi]: the hull of the frames whose maps the block's frames read, link by link.
  int lo = begin, hi = end - 1;
  for (int link = 0; link < chain; ++link) {
    int new_lo = lo, new_hi = hi;
    for (int f = lo; f <= hi; ++f) {
      for (int s : dependencies[f].sources) {
        new_lo = std::min(new_lo, s);
        new_hi = std::max(new_hi, s);
      }
    }
    if (new_lo == lo && new_hi == hi) break;
    lo = new_lo;
    hi = new_hi;
  }
  int compute_begin = lo, compute_end = hi + 1;
  for (int f = lo; f <= hi; ++f) {
    compute_begin = std::min(compute_begin, std::max(0, f - dependencies[f].search_radius));
    compute_end = std::max(compute_end, std::min(n, f + dependencies[f].search_radius + 1));
    for (int s : dependencies[f].sources) {
      compute_begin = std::min(compute_begin, s);
      compute_end = std::max(compute_end, s + 1);
    }
  }
  return {compute_begin, compute_end};
}

}  // namespace urbanmvs::mvs
