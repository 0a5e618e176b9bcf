#include "urbanmvs/distributed/shard_plan.h"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>

#include "urbanmvs/core/log.h"
#include "urbanmvs/mvs/source_views.h"

namespace urbanmvs::distributed {

int PatchMatchReach(const mvs::PatchMatchOptions& options) {
  const int chain =
      options.num_geom_iterations > 0 ? options.num_scales * options.num_geom_iterations : 0;
  return options.max_source_offset * (chain + 1);
}

int PatchMatchChain(const mvs::PatchMatchOptions& options) {
  return options.num_geom_iterations > 0 ? options.num_scales * options.num_geom_iterations : 0;
}

std::vector<FrameDependency> PatchMatchDependencies(const std::vector<Pose>& poses,
                                                    const mvs::PatchMatchOptions& options) {
  const std::vector<mvs::SourceSelection> selection = mvs::SelectSourceViews(poses, options);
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

std::vector<Shard> PlanShards(const std::vector<FrameDependency>& dependencies, int num_ranks,
                              int chain) {
  std::vector<Shard> shards = PlanShards(static_cast<int>(dependencies.size()), num_ranks, 0);
  for (Shard& shard : shards) {
    const auto [compute_begin, compute_end] =
        ComputeRange(dependencies, shard.begin, shard.end, chain);
    shard.compute_begin = compute_begin;
    shard.compute_end = compute_end;
  }
  return shards;
}

std::vector<Shard> PlanShards(int num_frames, int num_ranks, int reach) {
  if (num_frames < 0)
    throw std::invalid_argument(StrCat("PlanShards: num_frames is ", num_frames, ", must be >= 0"));
  if (num_ranks < 1)
    throw std::invalid_argument(StrCat("PlanShards: num_ranks is ", num_ranks, ", must be >= 1"));
  if (reach < 0)
    throw std::invalid_argument(StrCat("PlanShards: reach is ", reach, ", must be >= 0"));
  std::vector<Shard> shards(num_ranks);
  for (int r = 0; r < num_ranks; ++r) {
    Shard& s = shards[r];
    s.rank = r;
    // Near-equal blocks: the first (num_frames % num_ranks) ranks get one frame more.
    // (With fewer frames than ranks the last ranks get none.)
    const int base = num_frames / num_ranks, extra = num_frames % num_ranks;
    s.begin = r * base + std::min(r, extra);
    s.end = s.begin + base + (r < extra ? 1 : 0);
    if (s.empty()) {
      s.compute_begin = s.compute_end = s.begin;
    } else {
      s.compute_begin = std::max(0, s.begin - reach);
      s.compute_end =
          static_cast<int>(std::min<int64_t>(num_frames, static_cast<int64_t>(s.end) + reach));
    }
  }
  return shards;
}

int TileOwner(int tile_x, int tile_y, int num_ranks) {
  if (num_ranks < 1)
    throw std::invalid_argument(StrCat("TileOwner: num_ranks is ", num_ranks, ", must be >= 1"));
  // splitmix64's finalizer over both coordinates: fixed, platform independent, and neighbouring
  // tiles (which the same frames fill) land on different ranks.
  uint64_t key =
      (static_cast<uint64_t>(static_cast<uint32_t>(tile_x)) << 32) | static_cast<uint32_t>(tile_y);
  key ^= key >> 30;
  key *= 0xbf58476d1ce4e5b9ull;
  key ^= key >> 27;
  key *= 0x94d049bb133111ebull;
  key ^= key >> 31;
  return static_cast<int>(key % static_cast<uint64_t>(num_ranks));
}

std::string DescribeShards(const std::vector<Shard>& shards) {
  std::string out;
  for (const Shard& s : shards) {
    if (s.empty()) {
      out += StrCat("rank ", s.rank, ": no frames\n");
    } else {
      out += StrCat("rank ", s.rank, ": frames ", s.begin, "..", s.end - 1, " (computes ",
                    s.compute_begin, "..", s.compute_end - 1, ")\n");
    }
  }
  return out;
}

}  // namespace urbanmvs::distributed
