#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include <pcl/PCLPointCloud2.h>
#include <pcl/io/pcd_io.h>

#include "temp_path.h"
#include "urbanmvs/core/log.h"
#include "urbanmvs/export/tile_writers.h"

namespace urbanmvs::map_export {
namespace {

namespace fs = std::filesystem;

void AddField(pcl::PCLPointCloud2* cloud, const char* name, uint8_t datatype, uint32_t* offset) {
  pcl::PCLPointField f;
  f.name = name;
  f.offset = *offset;
  f.datatype = datatype;
  f.count = 1;
  cloud->fields.push_back(f);
  *offset += 4;
}

}  // namespace

void WriteTilePcd(const std::string& path, const map::TileCloud& tile, bool normals, bool colors) {
  const map::TileCloud& t = tile;
  normals = normals && t.cloud.HasNormals();
  colors = colors && t.cloud.HasColors();
  pcl::PCLPointCloud2 cloud;
  uint32_t offset = 0;
  for (const char* name : {"x", "y", "z"})
    AddField(&cloud, name, pcl::PCLPointField::FLOAT32, &offset);
  const uint32_t rgb_offset = offset;
  if (colors) AddField(&cloud, "rgb", pcl::PCLPointField::FLOAT32, &offset);
  const uint32_t normal_offset = offset;
  if (normals) {
    for (const char* name : {"normal_x", "normal_y", "normal_z"}) {
      AddField(&cloud, name, pcl::PCLPointField::FLOAT32, &offset);
    }
  }
  const uint32_t count_offset = offset;
  AddField(&cloud, "count", pcl::PCLPointField::UINT32, &offset);
  cloud.point_step = offset;
  cloud.width = static_cast<uint32_t>(t.cloud.size());
  cloud.height = 1;
  cloud.is_dense = true;
  cloud.row_step = cloud.point_step * cloud.width;
  cloud.data.resize(static_cast<size_t>(cloud.row_step));
  for (size_t i = 0; i < t.cloud.size(); ++i) {
    uint8_t* p = cloud.data.data() + i * cloud.point_step;
    std::memcpy(p, t.cloud.points[i].data(), 12);
    if (colors) {
      const Color& c = t.cloud.colors[i];
      const uint32_t packed = (uint32_t{c[0]} << 16) | (uint32_t{c[1]} << 8) | uint32_t{c[2]};
      std::memcpy(p + rgb_offset, &packed, 4);
    }
    if (normals) std::memcpy(p + normal_offset, t.cloud.normals[i].data(), 12);
    std::memcpy(p + count_offset, &t.counts[i], 4);
  }
  // PCL writes the header; the data are written here with checked writes: PCL's writeBinary maps
  // the file into memory, and on a full disk the first store into it kills the process (SIGBUS).
  internal::TempPath temp(path);
  const std::string header = pcl::PCDWriter().generateHeaderBinary(cloud, Eigen::Vector4f::Zero(),
                                                                   Eigen::Quaternionf::Identity()) +
                             "DATA binary\n";
  std::FILE* f = std::fopen(temp.path().c_str(), "wb");
  if (f == nullptr) throw InputError(path, StrCat("cannot write: ", std::strerror(errno)));
  bool ok = std::fwrite(header.data(), 1, header.size(), f) == header.size() &&
            std::fwrite(cloud.data.data(), 1, cloud.data.size(), f) == cloud.data.size();
  ok = std::fflush(f) == 0 && ok;
  const int error = errno;
  ok = std::fclose(f) == 0 && ok;
  if (!ok) {
    const int e = error != 0 ? error : errno;
    if (e == ENOSPC) {
      throw InputError(
          path, StrCat("cannot write: the disk of ", fs::path(path).parent_path().string(),
                       " is full (the tile needs ", header.size() + cloud.data.size(), " bytes)"));
    }
    throw InputError(path, StrCat("cannot write: ", std::strerror(e)));
  }
  temp.Commit();
}

}  // namespace urbanmvs::map_export
