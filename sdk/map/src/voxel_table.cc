#include "voxel_table.h"

#include <algorithm>

namespace urbanmvs::map::internal {

void VoxelTable::Shard::Rehash(size_t capacity) {
  std::vector<Entry> old;
  old.swap(entries_);
  entries_.assign(capacity, Entry{kEmptyKey, VoxelSum{}});
  entries_.shrink_to_fit();
  const size_t mask = capacity - 1;
  for (const Entry& e : old) {
    if (e.key == kEmptyKey) continue;
    size_t i = Hash(e.key) & mask;
    while (entries_[i].key != kEmptyKey) i = (i + 1) & mask;
    entries_[i] = e;
  }
}

void VoxelTable::Shard::AppendOccupied(std::vector<const Entry*>* out) const {
  for (const Entry& e : entries_) {
    if (e.key != kEmptyKey) out->push_back(&e);
  }
}

size_t VoxelTable::size() const {
  size_t n = 0;
  for (const Shard& s : shards_) n += s.size();
  return n;
}

size_t VoxelTable::MemoryBytes() const {
  size_t n = 0;
  for (const Shard& s : shards_) n += s.MemoryBytes();
  return n;
}

void VoxelTable::ReserveMore(size_t n) {
  // The hash spreads keys evenly: an eighth each, with a margin for the spread.
  const size_t per_shard = n / kShards + n / (4 * kShards) + 16;
  for (Shard& s : shards_) s.Reserve(s.size() + per_shard);
}

std::vector<const VoxelTable::Entry*> VoxelTable::Sorted() const {
  std::vector<const Entry*> out;
  out.reserve(size());
  for (const Shard& s : shards_) s.AppendOccupied(&out);
  std::sort(out.begin(), out.end(), [](const Entry* a, const Entry* b) { return a->key < b->key; });
  return out;
}

}  // namespace urbanmvs::map::internal
