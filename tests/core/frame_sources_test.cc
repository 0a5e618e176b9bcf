// SubFrameSource and CachedFrameSource over a source that counts its loads.
#include "urbanmvs/core/frame_sources.h"

#include <atomic>
#include <stdexcept>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

namespace urbanmvs {
namespace {

// Frame i's image is one pixel of value i (its stereo partner's: 100 + i).
class CountingSource : public FrameSource {
 public:
  explicit CountingSource(int n) : n_(n) {}
  int size() const override { return n_; }
  Frame Info(int i) const override {
    Frame f;
    f.index = 10 + i;
    return f;
  }
  Frame Load(int i) const override {
    ++loads;
    Frame f = Info(i);
    f.image = ImageU8(1, 1, 1, static_cast<uint8_t>(i));
    return f;
  }
  bool HasRight() const override { return true; }
  Frame RightInfo(int i) const override { return Info(i); }
  Frame LoadRight(int i) const override {
    ++loads;
    Frame f = Info(i);
    f.image = ImageU8(1, 1, 1, static_cast<uint8_t>(100 + i));
    return f;
  }
  std::string Source() const override { return "counting"; }
  mutable std::atomic<int> loads{0};

 private:
  int n_;
};

TEST(SubFrameSource, NumbersItsFramesFromZero) {
  const CountingSource base(10);
  const SubFrameSource sub(base, 3, 7);
  EXPECT_EQ(sub.size(), 4);
  EXPECT_EQ(sub.Info(0).index, 13);
  EXPECT_EQ(sub.Load(3).image(0, 0), 6);
  EXPECT_EQ(sub.LoadRight(1).image(0, 0), 104);
  EXPECT_TRUE(sub.HasRight());
  EXPECT_EQ(sub.Source(), "counting");
  EXPECT_THROW(SubFrameSource(base, 5, 11), std::invalid_argument);
  EXPECT_THROW(SubFrameSource(base, 5, 4), std::invalid_argument);
  EXPECT_NO_THROW(SubFrameSource(base, 10, 10));
}

TEST(CachedFrameSource, ReadsAFrameOnceWhileItIsAmongTheLastUsed) {
  const CountingSource base(20);
  const CachedFrameSource cached(base, 3);
  EXPECT_EQ(cached.Load(0).image(0, 0), 0);
  EXPECT_EQ(cached.Load(1).image(0, 0), 1);
  EXPECT_EQ(cached.Load(0).image(0, 0), 0);         // a hit: 0 is the most recent again
  EXPECT_EQ(cached.LoadRight(0).image(0, 0), 100);  // the partner is another entry
  EXPECT_EQ(base.loads, 3);
  EXPECT_EQ(cached.base_loads(), 3);
  cached.Load(2);  // evicts frame 1, the least recently used
  EXPECT_EQ(base.loads, 4);
  cached.Load(0);
  cached.LoadRight(0);
  EXPECT_EQ(base.loads, 4);
  cached.Load(1);
  EXPECT_EQ(base.loads, 5);
  EXPECT_EQ(cached.Info(5).index, 15);  // no load
  EXPECT_EQ(base.loads, 5);
}

TEST(CachedFrameSource, ThreadsShareTheFrames) {
  const CountingSource base(64);
  const CachedFrameSource cached(base, 64);
  std::vector<std::thread> threads;
  std::atomic<int> wrong{0};
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&] {
      for (int round = 0; round < 3; ++round)
        for (int i = 0; i < 64; ++i)
          if (cached.Load(i).image(0, 0) != i) ++wrong;
    });
  }
  for (std::thread& t : threads) t.join();
  EXPECT_EQ(wrong, 0);
  // Each frame at least once, at most once per thread that missed it at the same time.
  EXPECT_GE(base.loads, 64);
  EXPECT_LE(base.loads, 4 * 64);
  const int after = base.loads;
  for (int i = 0; i < 64; ++i) cached.Load(i);
  EXPECT_EQ(base.loads, after);
}

}  // namespace
}  // namespace urbanmvs
