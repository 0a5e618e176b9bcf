#include "voxel_table.h"

#include <algorithm>

namespace urbanmvs::map::internal {

void VoxelTable::Rehash(size_t capacity) {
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

std::vector<const VoxelTable::Entry*> VoxelTable::Sorted() const {
  std::vector<const Entry*> out;
  out.reserve(size_);
  for (const Entry& e : entries_) {
    if (e.key != kEmptyKey) out.push_back(&e);
  }
  std::sort(out.begin(), out.end(), [](const Entry* a, const Entry* b) { return a->key < b->key; });
  return out;
}

}  // namespace urbanmvs::map::internal
