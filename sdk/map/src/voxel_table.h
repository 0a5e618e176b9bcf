// The voxels of one tile in memory: kShards open-addressing hash tables (linear probing,
// power-of-two capacity, at most 3/4 full) of 64-byte entries, so that its memory is exactly the
// entries' bytes and the budget of the tile map can be accounted for without guessing. A voxel
// lives in the shard its key's hash names: threads that fill different shards never meet, so a
// tile's points are summed in parallel and still in their input order per voxel.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace urbanmvs::map::internal {

// Sums over the points of a voxel; the means are taken when the tile is read. Positions are summed
// in double relative to the tile corner, so sums are exact enough and reproducible bit for bit.
struct VoxelSum {
  double position[3];  // metres, relative to the tile's corner (x_min, y_min, 0)
  float normal[3];     // sum of unit normals
  float color[3];      // sum of 0-255 colours of the points that had one
  uint32_t count;      // points
  uint32_t color_count;
};

// Key of a voxel within its tile: x and y indices in [0, 65535) (16 bits each), z index (32 bits,
// signed, from the map's z = 0). No valid key equals kEmptyKey.
inline uint64_t VoxelKey(int ix, int iy, int32_t iz) {
  return (static_cast<uint64_t>(static_cast<uint32_t>(iz)) << 32) |
         (static_cast<uint64_t>(iy) << 16) | static_cast<uint64_t>(ix);
}
inline int KeyX(uint64_t key) { return static_cast<int>(key & 0xFFFFu); }
inline int KeyY(uint64_t key) { return static_cast<int>((key >> 16) & 0xFFFFu); }
inline int32_t KeyZ(uint64_t key) { return static_cast<int32_t>(static_cast<uint32_t>(key >> 32)); }
constexpr uint64_t kEmptyKey = ~0ull;

class VoxelTable {
 public:
  struct Entry {
    uint64_t key;
    VoxelSum sum;
  };
  static_assert(sizeof(Entry) == 64, "a voxel entry is one cache line");

  // One hash table.
  class Shard {
   public:
    // The voxel of `key`, zero-initialized if new.
    VoxelSum& operator[](uint64_t key) {
      if ((size_ + 1) * 4 > entries_.size() * 3) Grow();
      const size_t mask = entries_.size() - 1;
      for (size_t i = Hash(key) & mask;; i = (i + 1) & mask) {
        Entry& e = entries_[i];
        if (e.key == key) return e.sum;
        if (e.key == kEmptyKey) {
          e.key = key;
          e.sum = VoxelSum{};
          ++size_;
          return e.sum;
        }
      }
    }
    // Brings the cache line where `key`'s probe starts closer (a no-op on an empty shard).
    void Prefetch(uint64_t key) const {
      if (!entries_.empty()) __builtin_prefetch(&entries_[Hash(key) & (entries_.size() - 1)], 1);
    }
    size_t size() const { return size_; }
    size_t MemoryBytes() const { return entries_.capacity() * sizeof(Entry); }
    // Makes room for n voxels without rehashing.
    void Reserve(size_t n) {
      size_t capacity = 16;
      while (capacity * 3 < n * 4 + 4) capacity *= 2;
      if (capacity > entries_.size()) Rehash(capacity);
    }
    void AppendOccupied(std::vector<const Entry*>* out) const;

   private:
    void Grow() { Rehash(entries_.empty() ? 16 : entries_.size() * 2); }
    void Rehash(size_t capacity);

    std::vector<Entry> entries_;
    size_t size_ = 0;
  };

  static constexpr int kShards = 8;
  // The shard of `key`: the top bits of its hash (the slot within the shard takes the low ones).
  static int ShardOf(uint64_t key) { return static_cast<int>(Hash(key) >> 61); }
  static_assert(kShards == 8, "ShardOf takes the top 3 bits");

  VoxelTable() = default;

  // The voxel of `key`, zero-initialized if new.
  VoxelSum& operator[](uint64_t key) { return shards_[ShardOf(key)][key]; }
  Shard& shard(int s) { return shards_[s]; }

  size_t size() const;
  size_t MemoryBytes() const;
  // Makes room for n more voxels spread evenly over the shards.
  void ReserveMore(size_t n);

  // The occupied entries sorted by key (the order of the tile files).
  std::vector<const Entry*> Sorted() const;

  static size_t Hash(uint64_t key) {
    // splitmix64's finalizer: neighbouring voxels land far apart.
    key ^= key >> 30;
    key *= 0xbf58476d1ce4e5b9ull;
    key ^= key >> 27;
    key *= 0x94d049bb133111ebull;
    key ^= key >> 31;
    return static_cast<size_t>(key);
  }

 private:
  Shard shards_[kShards];
};

}  // namespace urbanmvs::map::internal
