#include "urbanmvs/core/parallel.h"

#include <atomic>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

namespace urbanmvs {
namespace {

TEST(ParallelFor, VisitsEveryIndexOnce) {
  std::vector<std::atomic<int>> hits(1000);
  ParallelFor(
      0, 1000, [&](int i) { hits[i]++; }, 4);
  for (auto& h : hits) EXPECT_EQ(h.load(), 1);
}

TEST(ParallelFor, PropagatesExceptions) {
  EXPECT_THROW(ParallelFor(
                   0, 100,
                   [](int i) {
                     if (i == 57) throw std::runtime_error("x");
                   },
                   3),
               std::runtime_error);
}

}  // namespace
}  // namespace urbanmvs
