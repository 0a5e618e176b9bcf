#include "urbanmvs/distributed/map_spill.h"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "test_data.h"
#include "urbanmvs/core/error.h"
#include "urbanmvs/distributed/device_binding.h"

namespace fs = std::filesystem;

namespace urbanmvs::distributed {
namespace {

DepthNormalMaps Maps(int w, int h, bool cost) {
  DepthNormalMaps m = DepthNormalMaps::Allocate(w, h);
  for (size_t i = 0; i < m.depth.size(); ++i) m.depth.data()[i] = 1.f + 0.37f * i;
  for (size_t i = 0; i < m.normal.size(); ++i) m.normal.data()[i] = -0.001f * i;
  if (cost) {
    for (size_t i = 0; i < m.cost.size(); ++i) m.cost.data()[i] = 0.01f * (i % 200);
  } else {
    m.cost = ImageF();
  }
  return m;
}

bool Same(const ImageF& a, const ImageF& b) {
  return a.SameShape(b) && a.channels() == b.channels() &&
         std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

TEST(MapSpillTest, RoundTripsWhatFusionReadsBitForBitAndDeletesTheFile) {
  const MapSpill spill((fs::path(testing::TempDir("spill")) / "pending").string());
  const DepthNormalMaps a = Maps(13, 7, true), b = Maps(5, 4, false);
  spill.Put(12, a);
  spill.Put(13, b);
  spill.Put(14, DepthNormalMaps());  // a skipped frame
  EXPECT_TRUE(fs::exists(spill.PathOf(12)));
  const DepthNormalMaps a2 = spill.Take(12), b2 = spill.Take(13), e = spill.Take(14);
  EXPECT_TRUE(Same(a.depth, a2.depth));
  EXPECT_TRUE(Same(a.normal, a2.normal));
  EXPECT_TRUE(Same(a.cost, a2.cost));
  EXPECT_TRUE(Same(b.depth, b2.depth));
  EXPECT_TRUE(b2.cost.empty());
  EXPECT_TRUE(e.empty());
  EXPECT_FALSE(fs::exists(spill.PathOf(12)));
}

void ExpectTakeError(const MapSpill& spill, int frame, const std::string& problem) {
  try {
    spill.Take(frame);
    FAIL() << "no error for " << problem;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(spill.PathOf(frame)), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(problem), std::string::npos) << e.what();
  }
}

TEST(MapSpillTest, BadFilesNameThePathAndTheProblem) {
  const MapSpill spill(testing::TempDir("spill_bad"));
  ExpectTakeError(spill, 3, "missing");
  spill.Put(4, Maps(6, 6, true));
  std::string bytes;
  {
    std::ifstream in(spill.PathOf(4), std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  auto write = [&](int frame, const std::string& content) {
    std::ofstream(spill.PathOf(frame), std::ios::binary) << content;
  };
  write(5, bytes.substr(0, 10));
  ExpectTakeError(spill, 5, "truncated");
  write(6, bytes.substr(0, bytes.size() - 4));
  ExpectTakeError(spill, 6, "size mismatch");
  std::string magic = bytes;
  magic[1] = 'X';
  write(7, magic);
  ExpectTakeError(spill, 7, "bad magic");
  std::string header = bytes;
  header[8 + 3] = static_cast<char>(0x80);  // width's top byte: negative
  write(8, header);
  ExpectTakeError(spill, 8, "corrupt header");
}

TEST(VisibleDeviceForRankTest, RanksOfAHostTakeTheGpusInTurn) {
  EXPECT_EQ(VisibleDeviceForRank(0, 4, ""), "0");
  EXPECT_EQ(VisibleDeviceForRank(3, 4, ""), "3");
  EXPECT_EQ(VisibleDeviceForRank(5, 4, ""), "1");  // oversubscribed: two ranks per GPU
  EXPECT_EQ(VisibleDeviceForRank(1, 2, "4,6"), "6");
  EXPECT_EQ(VisibleDeviceForRank(2, 2, "GPU-a1,GPU-b2,GPU-c3"), "GPU-a1");
  EXPECT_THROW(VisibleDeviceForRank(0, 0, ""), std::invalid_argument);
  EXPECT_THROW(VisibleDeviceForRank(-1, 2, ""), std::invalid_argument);
  try {
    VisibleDeviceForRank(0, 4, "0,1");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("lists 2 device(s), --gpus asks for 4"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace urbanmvs::distributed
