#include "urbanmvs/io/ply_io.h"

#include <cmath>
#include <cstring>
#include <string>

#include <gtest/gtest.h>

#include "io_test_util.h"
#include "test_data.h"

namespace urbanmvs::io {
namespace {

using testing::TempDir;

PointCloud MadeUpCloud(bool normals, bool colors) {
  PointCloud cloud;
  for (int i = 0; i < 50; ++i) {
    cloud.points.emplace_back(0.5f * i, -1.0f / (i + 1), 1e5f + i);
    if (normals) cloud.normals.push_back(Eigen::Vector3f(i, 1, -2).normalized());
    if (colors) cloud.colors.emplace_back(uint8_t(i), uint8_t(255 - i), uint8_t(i * 5));
  }
  return cloud;
}

TEST(PlyIo, BinaryRoundTripWithAndWithoutAttributes) {
  const std::string dir = TempDir("ply");
  for (int variant = 0; variant < 4; ++variant) {
    const PointCloud cloud = MadeUpCloud(variant & 1, variant & 2);
    const std::string path = dir + "/c" + std::to_string(variant) + ".ply";
    WritePly(path, cloud);
    const PointCloud back = ReadPly(path);
    EXPECT_EQ(back.points, cloud.points);
    EXPECT_EQ(back.normals, cloud.normals);
    EXPECT_EQ(back.colors, cloud.colors);
  }
  WritePly(dir + "/empty.ply", PointCloud());
  EXPECT_TRUE(ReadPly(dir + "/empty.ply").empty());
}

TEST(PlyIo, AsciiDoublesExtraPropertiesAndFaces) {
  const std::string dir = TempDir("ply_ascii");
  WriteBytes(
      dir + "/a.ply",
      "ply\nformat ascii 1.0\ncomment made by hand\n"
      "element camera 1\nproperty float focal\n"
      "element vertex 3\nproperty double x\nproperty double y\nproperty double z\n"
      "property float confidence\nproperty uchar red\nproperty uchar green\nproperty uchar blue\n"
      "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
      "700\n"
      "1 2 3 0.5 255 0 10\n-1.5 0 2.25 0.1 1 2 3\n4 5 6 1 7 8 9\n"
      "3 0 1 2\n");
  const PointCloud cloud = ReadPly(dir + "/a.ply");
  ASSERT_EQ(cloud.size(), 3u);
  EXPECT_EQ(cloud.points[1], Eigen::Vector3f(-1.5f, 0, 2.25f));
  EXPECT_FALSE(cloud.HasNormals());
  ASSERT_TRUE(cloud.HasColors());
  EXPECT_EQ(cloud.colors[0], Color(255, 0, 10));
  EXPECT_EQ(cloud.colors[2], Color(7, 8, 9));
  // Binary with a list element before the vertices and float colours in 0..1.
  std::string b =
      "ply\nformat binary_little_endian 1.0\nelement meta 2\nproperty list uchar short ids\n"
      "element vertex 2\nproperty float x\nproperty float y\nproperty float z\n"
      "property float red\nproperty float green\nproperty float blue\nend_header\n";
  const uint8_t n0 = 1, n1 = 2;
  const int16_t ids[3] = {7, 8, 9};
  b.append(reinterpret_cast<const char*>(&n0), 1).append(reinterpret_cast<const char*>(ids), 2);
  b.append(reinterpret_cast<const char*>(&n1), 1).append(reinterpret_cast<const char*>(ids + 1), 4);
  const float v[12] = {1, 2, 3, 1, 0.5f, 0, 4, 5, 6, 0, 0, 0.2f};
  b.append(reinterpret_cast<const char*>(v), sizeof(v));
  WriteBytes(dir + "/b.ply", b);
  const PointCloud binary = ReadPly(dir + "/b.ply");
  ASSERT_EQ(binary.size(), 2u);
  EXPECT_EQ(binary.points[1], Eigen::Vector3f(4, 5, 6));
  EXPECT_EQ(binary.colors[0], Color(255, 128, 0));
  EXPECT_EQ(binary.colors[1], Color(0, 0, 51));
}

TEST(PlyIo, BadInput) {
  const std::string dir = TempDir("ply_bad");
  ExpectInputError([&] { ReadPly(dir + "/none.ply"); }, dir + "/none.ply", "No such file");
  WritePly(dir + "/c.ply", MadeUpCloud(true, true));
  const std::string bytes = ReadBytes(dir + "/c.ply");
  WriteBytes(dir + "/cut.ply", bytes.substr(0, bytes.size() - 7));
  ExpectInputError([&] { ReadPly(dir + "/cut.ply"); }, dir + "/cut.ply", "truncated");
  WriteBytes(dir + "/cut_header.ply", bytes.substr(0, 60));
  ExpectInputError([&] { ReadPly(dir + "/cut_header.ply"); }, dir + "/cut_header.ply",
                   "no end_header");
  WriteBytes(dir + "/magic.ply", "PLY\n" + bytes.substr(4));
  ExpectInputError([&] { ReadPly(dir + "/magic.ply"); }, dir + "/magic.ply", "not a PLY file");
  std::string big = bytes;
  big.replace(big.find("binary_little_endian"), 20, "binary_big_endian");
  WriteBytes(dir + "/big.ply", big);
  ExpectInputError([&] { ReadPly(dir + "/big.ply"); }, dir + "/big.ply", "binary_big_endian");
  std::string huge = bytes;
  huge.replace(huge.find("vertex 50"), 9, "vertex 99999999999");
  WriteBytes(dir + "/huge.ply", huge);
  ExpectInputError([&] { ReadPly(dir + "/huge.ply"); }, dir + "/huge.ply",
                   "truncated: 99999999999");
  WriteBytes(dir + "/noxyz.ply",
             "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"
             "property float y\nend_header\n1 2\n");
  ExpectInputError([&] { ReadPly(dir + "/noxyz.ply"); }, dir + "/noxyz.ply", "no x, y and z");
  WriteBytes(dir + "/nan.ply",
             "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\n"
             "property float y\nproperty float z\nend_header\n1 2 3\n4 nan 6\n");
  ExpectInputError([&] { ReadPly(dir + "/nan.ply"); }, dir + "/nan.ply", "vertex 1 is not finite");
  WriteBytes(dir + "/word.ply",
             "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"
             "property float y\nproperty float z\nend_header\n1 two 3\n");
  ExpectInputError([&] { ReadPly(dir + "/word.ply"); }, dir + "/word.ply", "'two' is not a number");
  WriteBytes(dir + "/type.ply",
             "ply\nformat ascii 1.0\nelement vertex 1\nproperty quad x\nend_header\n");
  ExpectInputError([&] { ReadPly(dir + "/type.ply"); }, dir + "/type.ply",
                   "header line 4: bad property");
  PointCloud inconsistent = MadeUpCloud(true, false);
  inconsistent.normals.pop_back();
  ExpectInputError([&] { WritePly(dir + "/x.ply", inconsistent); }, dir + "/x.ply", "49 normals");
}

// Found with ply_fuzzer (each input is also in tests/fuzz/corpus/ply_fuzzer/): counts of an ASCII
// file were not checked before allocating, an element without properties was skipped count times,
// and NaN list lengths and colours were cast to integers.
TEST(PlyIo, HostileCountsAndValues) {
  const std::string dir = TempDir("ply_hostile");
  const std::string xyz = "property float x\nproperty float y\nproperty float z\n";
  const std::string ascii = "ply\nformat ascii 1.0\n";
  auto expect = [&](const std::string& name, const std::string& text, const std::string& problem) {
    WriteBytes(dir + "/" + name, text);
    ExpectInputError([&] { ReadPly(dir + "/" + name); }, dir + "/" + name, problem);
  };
  expect("huge_ascii.ply", ascii + "element vertex 1000000000000\n" + xyz + "end_header\n1 2 3\n",
         "truncated: 1000000000000 vertices of at least 6 bytes each, the file has 6 bytes");
  expect("nan_list.ply",
         ascii + "element face 1\nproperty list uchar int idx\nelement vertex 1\n" + xyz +
             "end_header\nnan\n1 2 3\n",
         "face 0: list length nan is not a count >= 0");
  expect("negative_list.ply",
         ascii + "element vertex 1\n" + xyz + "property list char int idx\nend_header\n1 2 3 -2\n",
         "vertex 0: list length -2 is not a count >= 0");
  expect("nan_colour.ply",
         ascii + "element vertex 1\n" + xyz +
             "property uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n"
             "1 2 3 nan 0 0\n",
         "vertex 0: colour is not a number");
  expect("nan_normal.ply",
         ascii + "element vertex 1\n" + xyz +
             "property float nx\nproperty float ny\nproperty float nz\nend_header\n1 2 3 0 nan 1\n",
         "vertex 0: normal is not finite");
  expect("beyond_float.ply", ascii + "element vertex 1\n" + xyz + "end_header\n1 1e39 3\n",
         "vertex 0 is not finite (1, 1e+39, 3)");
  // 10^14 elements without properties hold no data: skipped at once, not counted through.
  WriteBytes(
      dir + "/empty_elements.ply",
      ascii + "element face 100000000000000\nelement vertex 1\n" + xyz + "end_header\n1 2 3\n");
  const PointCloud cloud = ReadPly(dir + "/empty_elements.ply");
  ASSERT_EQ(cloud.size(), 1u);
  EXPECT_EQ(cloud.points[0], Eigen::Vector3f(1, 2, 3));
}

}  // namespace
}  // namespace urbanmvs::io
