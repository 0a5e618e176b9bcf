#include "urbanmvs/distributed/shard_plan.h"

#include <algorithm>
#include <cstdint>
#include <stdexcept>

#include "urbanmvs/core/log.h"

namespace urbanmvs::distributed {

int PatchMatchReach(const mvs::PatchMatchOptions& options) {
  const int chain =
      options.num_geom_iterations > 0 ? options.num_scales * options.num_geom_iterations : 0;
  return options.max_source_offset * (chain + 1);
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
    s.begin = static_cast<int>(static_cast<int64_t>(num_frames) * r / num_ranks);
    s.end = static_cast<int>(static_cast<int64_t>(num_frames) * (r + 1) / num_ranks);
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
