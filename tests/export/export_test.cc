// Export of a tile map: PCD read back through PCL's reader, LAS 1.4 through a minimal reader
// written here from the specification, PLY through io, and Autoware's metadata.
#include <sched.h>
#include <sys/mount.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>

#include <gtest/gtest.h>
#include <pcl/PCLPointCloud2.h>
#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>
#include <yaml-cpp/yaml.h>

#include "test_data.h"
#include "urbanmvs/core/error.h"
#include "urbanmvs/core/log.h"
#include "urbanmvs/export/map_export.h"
#include "urbanmvs/export/tile_writers.h"
#include "urbanmvs/io/ply_io.h"
#include "urbanmvs/map/tile_map.h"

namespace fs = std::filesystem;

namespace urbanmvs::map_export {
namespace {

// A finished map over a few tiles of a georeferenced frame.
std::string MakeMap(const std::string& name, bool finalize) {
  const std::string dir = testing::TempDir(name);
  map::TileMapOptions o;
  o.tile_size = 20.0;
  o.voxel_size = 0.25;
  map::TileMap m(dir, o, map::GeoreferencedMapFrame({49.0, 8.4, 110.0}, Pose::Identity()),
                 map::OpenMode::kCreate);
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> xy(-30.f, 30.f), z(-1.f, 12.f), u(-1.f, 1.f);
  std::uniform_int_distribution<int> c(0, 255);
  PointCloud cloud;
  for (int i = 0; i < 30000; ++i) {
    cloud.points.emplace_back(xy(rng), xy(rng), z(rng));
    cloud.normals.push_back(Eigen::Vector3f(u(rng), u(rng), 1.f).normalized());
    cloud.colors.emplace_back(c(rng), c(rng), c(rng));
  }
  m.Insert(cloud);
  if (finalize) {
    m.Finalize(1);
  } else {
    m.Checkpoint(1);
  }
  return dir;
}

struct LasFile {
  std::string signature;
  int version_major = 0, version_minor = 0;
  uint16_t header_size = 0, global_encoding = 0;
  uint32_t point_offset = 0, num_vlrs = 0, legacy_count = 0;
  int format = 0;
  uint16_t record_length = 0;
  uint64_t count = 0, count_return1 = 0;
  double scale[3], offset[3], max[3], min[3];
  std::vector<Eigen::Vector3d> points;
  std::vector<Eigen::Vector3i> rgb;
  std::vector<uint8_t> return_byte;
};

// Reads the fields of the LAS 1.4 public header this project writes, and format 7 points.
LasFile ReadLas(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  const std::string b(std::istreambuf_iterator<char>(in), {});
  if (b.size() < 375) throw InputError(path, "truncated header");
  auto get = [&](size_t offset, auto value) {
    std::memcpy(&value, b.data() + offset, sizeof(value));
    return value;
  };
  LasFile f;
  f.signature = b.substr(0, 4);
  f.global_encoding = get(6, uint16_t{});
  f.version_major = get(24, uint8_t{});
  f.version_minor = get(25, uint8_t{});
  f.header_size = get(94, uint16_t{});
  f.point_offset = get(96, uint32_t{});
  f.num_vlrs = get(100, uint32_t{});
  f.format = get(104, uint8_t{});
  f.record_length = get(105, uint16_t{});
  f.legacy_count = get(107, uint32_t{});
  for (int k = 0; k < 3; ++k) {
    f.scale[k] = get(131 + 8 * k, double{});
    f.offset[k] = get(155 + 8 * k, double{});
    f.max[k] = get(179 + 16 * k, double{});
    f.min[k] = get(187 + 16 * k, double{});
  }
  f.count = get(247, uint64_t{});
  f.count_return1 = get(255, uint64_t{});
  if (b.size() != f.point_offset + f.count * f.record_length) {
    throw InputError(path, "size does not match the point count");
  }
  for (uint64_t i = 0; i < f.count; ++i) {
    const size_t r = f.point_offset + i * f.record_length;
    Eigen::Vector3d p;
    for (int k = 0; k < 3; ++k) p[k] = get(r + 4 * k, int32_t{}) * f.scale[k] + f.offset[k];
    f.points.push_back(p);
    f.return_byte.push_back(get(r + 14, uint8_t{}));
    f.rgb.emplace_back(get(r + 30, uint16_t{}), get(r + 32, uint16_t{}), get(r + 34, uint16_t{}));
  }
  return f;
}

TEST(Export, WritesPcdLasPlyAndMetadata) {
  const std::string map_dir = MakeMap("export_map", true);
  const std::string out = testing::TempDir("export_out");
  ExportOptions o;
  o.ply = true;
  o.las = true;
  const ExportSummary s = ExportMap(map_dir, out, o);
  const map::MapReader reader(map_dir);
  const std::vector<map::TileId> tiles = reader.Tiles();
  EXPECT_EQ(tiles.size(), 16u);  // -30..30 m in 20 m tiles: 4 x 4
  EXPECT_EQ(s.tiles, 16);
  EXPECT_EQ(s.files.size(), 16u * 3 + 2);
  int64_t voxels = 0;
  for (const map::TileId& id : tiles) {
    const map::TileCloud t = reader.ReadTile(id);
    voxels += static_cast<int64_t>(t.cloud.size());
    const std::string stem = (fs::path(out) / "pointcloud_map" / StrCat(id.x, "_", id.y)).string();

    // PCD, through PCL's reader: typed, and field by field (count included).
    pcl::PointCloud<pcl::PointXYZRGBNormal> typed;
    ASSERT_EQ(pcl::io::loadPCDFile(stem + ".pcd", typed), 0);
    ASSERT_EQ(typed.size(), t.cloud.size());
    pcl::PCLPointCloud2 raw;
    ASSERT_EQ(pcl::io::loadPCDFile(stem + ".pcd", raw), 0);
    std::vector<std::string> names;
    for (const pcl::PCLPointField& field : raw.fields) names.push_back(field.name);
    EXPECT_EQ(names, (std::vector<std::string>{"x", "y", "z", "rgb", "normal_x", "normal_y",
                                               "normal_z", "count"}));
    for (size_t i = 0; i < t.cloud.size(); ++i) {
      const pcl::PointXYZRGBNormal& p = typed[i];
      ASSERT_EQ(Eigen::Vector3f(p.x, p.y, p.z), t.cloud.points[i]);
      ASSERT_EQ(Eigen::Vector3f(p.normal_x, p.normal_y, p.normal_z), t.cloud.normals[i]);
      ASSERT_EQ(p.r, t.cloud.colors[i][0]);
      ASSERT_EQ(p.g, t.cloud.colors[i][1]);
      ASSERT_EQ(p.b, t.cloud.colors[i][2]);
      uint32_t count = 0;
      std::memcpy(&count, raw.data.data() + i * raw.point_step + raw.fields[7].offset, 4);
      ASSERT_EQ(count, t.counts[i]);
    }

    // LAS 1.4, point format 7.
    const LasFile las = ReadLas(stem + ".las");
    EXPECT_EQ(las.signature, "LASF");
    EXPECT_EQ(las.version_major, 1);
    EXPECT_EQ(las.version_minor, 4);
    EXPECT_EQ(las.header_size, 375);
    EXPECT_EQ(las.point_offset, 375u);
    EXPECT_EQ(las.num_vlrs, 0u);
    EXPECT_EQ(las.format, 7);
    EXPECT_EQ(las.record_length, 36);
    EXPECT_EQ(las.legacy_count, 0u);
    EXPECT_EQ(las.global_encoding & 16, 16);
    EXPECT_EQ(las.count, t.cloud.size());
    EXPECT_EQ(las.count_return1, t.cloud.size());
    EXPECT_EQ(las.offset[0], t.x_min);
    EXPECT_EQ(las.offset[1], t.y_min);
    Eigen::Vector3d lo = las.points[0], hi = las.points[0];
    for (size_t i = 0; i < t.cloud.size(); ++i) {
      ASSERT_LE((las.points[i] - t.cloud.points[i].cast<double>()).cwiseAbs().maxCoeff(),
                0.0005 + 1e-6);
      ASSERT_EQ(las.rgb[i], t.cloud.colors[i].cast<int>() * 257);
      ASSERT_EQ(las.return_byte[i], 0x11);
      lo = lo.cwiseMin(las.points[i]);
      hi = hi.cwiseMax(las.points[i]);
    }
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(las.min[k], lo[k], 1e-9);
      EXPECT_NEAR(las.max[k], hi[k], 1e-9);
    }

    // PLY, through io.
    const PointCloud ply = io::ReadPly(stem + ".ply");
    ASSERT_EQ(ply.size(), t.cloud.size());
    EXPECT_EQ(ply.points, t.cloud.points);
    EXPECT_EQ(ply.colors, t.cloud.colors);
  }
  EXPECT_EQ(s.points, voxels);

  // Autoware's metadata: every PCD with its tile corner.
  const YAML::Node meta = YAML::LoadFile((fs::path(out) / "pointcloud_map_metadata.yaml").string());
  EXPECT_EQ(meta["x_resolution"].as<double>(), 20.0);
  EXPECT_EQ(meta["y_resolution"].as<double>(), 20.0);
  EXPECT_EQ(meta.size(), 2 + tiles.size());
  for (const map::TileId& id : tiles) {
    const YAML::Node corner = meta[StrCat(id.x, "_", id.y, ".pcd")];
    ASSERT_TRUE(corner.IsSequence());
    EXPECT_EQ(corner[0].as<double>(), id.x * 20.0);
    EXPECT_EQ(corner[1].as<double>(), id.y * 20.0);
  }
  const YAML::Node projector = YAML::LoadFile((fs::path(out) / "map_projector_info.yaml").string());
  EXPECT_EQ(projector["projector_type"].as<std::string>(), "LocalCartesianUTM");
  EXPECT_EQ(projector["map_origin"]["latitude"].as<double>(), 49.0);
  // No temporary files left.
  for (const auto& e : fs::recursive_directory_iterator(out)) {
    EXPECT_NE(e.path().filename().string()[0], '.') << e.path();
  }
  fs::remove_all(map_dir);
  fs::remove_all(out);
}

TEST(Export, OptionsAndPrefix) {
  const std::string map_dir = MakeMap("export_options", true);
  const std::string out = testing::TempDir("export_options_out");
  ExportOptions o;
  o.normals = false;
  o.colors = false;
  o.prefix = "street-";
  const ExportSummary s = ExportMap(map_dir, out, o);
  EXPECT_EQ(s.files.size(), 16u + 2);
  pcl::PCLPointCloud2 raw;
  ASSERT_EQ(
      pcl::io::loadPCDFile((fs::path(out) / "pointcloud_map" / "street-0_0.pcd").string(), raw), 0);
  ASSERT_EQ(raw.fields.size(), 4u);  // x y z count
  EXPECT_EQ(raw.fields[3].name, "count");
  const YAML::Node meta = YAML::LoadFile((fs::path(out) / "pointcloud_map_metadata.yaml").string());
  EXPECT_TRUE(meta["street--1_-1.pcd"].IsSequence());

  std::string error;
  ExportOptions none;
  none.pcd = false;
  EXPECT_FALSE(none.Check(&error));
  EXPECT_EQ(error, "pcd, ply, las: at least one format must be on");
  ExportOptions slash;
  slash.prefix = "../x";
  EXPECT_FALSE(slash.Check(&error));
  EXPECT_THROW(ExportMap(map_dir, out, slash), std::invalid_argument);
  fs::remove_all(map_dir);
  fs::remove_all(out);
}

TEST(Export, BadMapsAreNamed) {
  const std::string empty = testing::TempDir("export_empty");
  try {
    ExportMap(empty, empty + "/out", ExportOptions());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), empty);
    EXPECT_NE(e.problem().find("no manifest.txt"), std::string::npos);
  }
  // A checkpointed, unfinished map exports with a warning.
  const std::string map_dir = MakeMap("export_unfinished", false);
  std::vector<std::string> warnings;
  SetLogSink([&](LogLevel level, const std::string& m) {
    if (level == LogLevel::kWarning) warnings.push_back(m);
  });
  const ExportSummary s = ExportMap(map_dir, empty + "/out", ExportOptions());
  SetLogSink(nullptr);
  EXPECT_EQ(s.tiles, 16);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("not finished (checkpoint at frame 1)"), std::string::npos);
  // A damaged tile is named.
  for (const auto& e : fs::directory_iterator(fs::path(map_dir) / "tiles")) {
    std::ofstream(e.path(), std::ios::binary | std::ios::trunc) << "junk";
    break;
  }
  EXPECT_THROW(ExportMap(map_dir, empty + "/out2", ExportOptions()), InputError);
  fs::remove_all(map_dir);
  fs::remove_all(empty);
}

// On a full disk the PCD export says so (it said only that PCL's writer failed): the export runs in
// a child with its own mount namespace and a 16 KiB tmpfs over the output folder (root only;
// skipped otherwise).
TEST(Export, AFullDiskIsNamed) {
  const std::string map_dir = MakeMap("export_full_map", true);
  const std::string out = testing::TempDir("export_full_out");
  const std::string report = testing::TempDir("export_full_report") + "/report.txt";
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    if (unshare(CLONE_NEWNS) != 0 ||
        mount("none", "/", nullptr, MS_REC | MS_PRIVATE, nullptr) != 0 ||
        mount("tmpfs", out.c_str(), "tmpfs", 0, "size=16k") != 0) {
      std::ofstream(report) << "cannot mount a tmpfs: " << std::strerror(errno);
      _exit(77);
    }
    try {
      ExportMap(map_dir, out, ExportOptions());
      _exit(1);
    } catch (const InputError& e) {
      std::ofstream(report) << e.what();
      _exit(0);
    } catch (...) {
      _exit(2);
    }
  }
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  std::ifstream in(report);
  const std::string message((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_TRUE(WIFEXITED(status)) << "the export died of signal " << WTERMSIG(status);
  if (WEXITSTATUS(status) == 77) GTEST_SKIP() << message;
  ASSERT_EQ(WEXITSTATUS(status), 0) << "the export did not fail on a 16 KiB disk";
  EXPECT_NE(message.find(out), std::string::npos) << message;
  EXPECT_NE(message.find("is full (the tile needs"), std::string::npos) << message;
}

}  // namespace
}  // namespace urbanmvs::map_export
