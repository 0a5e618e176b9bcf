#include "urbanmvs/distributed/shard_plan.h"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>

#include "urbanmvs/core/log.h"

namespace urbanmvs::distributed {

std::vector<Shard> PlanShards(const std::vector<mvs::FrameDependency>& dependencies, int num_ranks,
                              int chain) {
  std::vector<Shard> shards = PlanShards(static_cast<int>(dependencies.size()), num_ranks, 0);
  for (Shard& shard : shards) {
    const auto [compute_begin, compute_end] =
        mvs::ComputeRange(dependencies, shard.begin, shard.end, chain);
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
