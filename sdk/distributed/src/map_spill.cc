#include "urbanmvs/distributed/map_spill.h"

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "urbanmvs/core/error.h"
#include "urbanmvs/core/log.h"
#include "urbanmvs/io/file_io.h"

namespace fs = std::filesystem;

namespace urbanmvs::distributed {
namespace {

// "UMVSMAP1", int32 width, int32 height, uint8 has_cost, then depth (w*h float32), normal (3*w*h)
// and, with has_cost, cost (w*h), native byte order (the file never leaves the rank).
constexpr char kMagic[8] = {'U', 'M', 'V', 'S', 'M', 'A', 'P', '1'};
constexpr size_t kHeaderBytes = sizeof(kMagic) + 2 * sizeof(int32_t) + 1;

void Append(const ImageF& image, std::string* out) {
  out->append(reinterpret_cast<const char*>(image.data()), image.size() * sizeof(float));
}

void Read(const char** p, ImageF* image) {
  std::memcpy(image->data(), *p, image->size() * sizeof(float));
  *p += image->size() * sizeof(float);
}

}  // namespace

MapSpill::MapSpill(std::string directory) : directory_(std::move(directory)) {
  std::error_code ec;
  fs::create_directories(directory_, ec);
  if (ec) throw InputError(directory_, "cannot create the folder: " + ec.message());
}

std::string MapSpill::PathOf(int frame) const {
  return (fs::path(directory_) / StrCat("maps_", frame, ".bin")).string();
}

void MapSpill::Put(int frame, const DepthNormalMaps& maps) const {
  const int32_t w = maps.depth.width(), h = maps.depth.height();
  const bool has_cost = !maps.cost.empty();
  std::string bytes(kMagic, sizeof(kMagic));
  bytes.append(reinterpret_cast<const char*>(&w), sizeof(w));
  bytes.append(reinterpret_cast<const char*>(&h), sizeof(h));
  bytes.push_back(has_cost ? 1 : 0);
  Append(maps.depth, &bytes);
  Append(maps.normal, &bytes);
  if (has_cost) Append(maps.cost, &bytes);
  io::WriteFileAtomically(PathOf(frame), bytes);
}

DepthNormalMaps MapSpill::Take(int frame) const {
  const std::string path = PathOf(frame);
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw InputError(path,
                     "missing: the maps of frame " + std::to_string(frame) + " were not spilled");
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  in.close();
  if (bytes.size() < kHeaderBytes) {
    throw InputError(
        path, StrCat("truncated: ", bytes.size(), " bytes, the header alone has ", kHeaderBytes));
  }
  if (std::memcmp(bytes.data(), kMagic, sizeof(kMagic)) != 0)
    throw InputError(path, "not a spilled map (bad magic)");
  int32_t w = 0, h = 0;
  std::memcpy(&w, bytes.data() + sizeof(kMagic), sizeof(w));
  std::memcpy(&h, bytes.data() + sizeof(kMagic) + sizeof(w), sizeof(h));
  const uint8_t has_cost = static_cast<uint8_t>(bytes[kHeaderBytes - 1]);
  if (w < 0 || h < 0 || w > 65536 || h > 65536 || has_cost > 1) {
    throw InputError(
        path, StrCat("corrupt header: ", w, "x", h, ", cost flag ", static_cast<int>(has_cost)));
  }
  const uint64_t pixels = static_cast<uint64_t>(w) * h;
  const uint64_t expected = kHeaderBytes + pixels * sizeof(float) * (4 + has_cost);
  if (bytes.size() != expected) {
    throw InputError(path, StrCat("size mismatch: ", w, "x", h, " maps need ", expected,
                                  " bytes, the file has ", bytes.size()));
  }
  DepthNormalMaps maps;
  if (pixels > 0) {
    maps.depth = ImageF(w, h, 1);
    maps.normal = ImageF(w, h, 3);
    const char* p = bytes.data() + kHeaderBytes;
    Read(&p, &maps.depth);
    Read(&p, &maps.normal);
    if (has_cost) {
      maps.cost = ImageF(w, h, 1);
      Read(&p, &maps.cost);
    }
  }
  std::error_code ec;
  fs::remove(path, ec);
  return maps;
}

}  // namespace urbanmvs::distributed
