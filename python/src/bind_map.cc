// Map folders as numpy point arrays, tile by tile.
#include <pybind11/stl.h>

#include <cstring>

#include "common.h"
#include "urbanmvs/map/tile_map.h"

namespace urbanmvs::python {
namespace {

template <class V, class T>
py::array_t<T> Rows(const std::vector<V>& v, int cols) {
  py::array_t<T> a({static_cast<py::ssize_t>(v.size()), static_cast<py::ssize_t>(cols)});
  static_assert(sizeof(V) % sizeof(T) == 0);
  if (!v.empty()) std::memcpy(a.mutable_data(), v.data(), v.size() * sizeof(V));
  return a;
}

}  // namespace

void BindMap(py::module_& m) {
  m.def(
      "read_map",
      [](const std::string& map_dir) {
        const map::MapReader reader(map_dir);
        py::list tiles;
        for (const map::TileId& id : reader.Tiles()) {
          const map::TileCloud t = reader.ReadTile(id);
          py::dict d;
          d["x"] = id.x;
          d["y"] = id.y;
          d["points"] = Rows<Eigen::Vector3f, float>(t.cloud.points, 3);
          d["normals"] = Rows<Eigen::Vector3f, float>(t.cloud.normals, 3);
          d["colors"] = Rows<Color, uint8_t>(t.cloud.colors, 3);
          d["counts"] =
              py::array_t<uint32_t>(static_cast<py::ssize_t>(t.counts.size()), t.counts.data());
          tiles.append(d);
        }
        py::dict out;
        out["complete"] = reader.complete();
        out["next_frame"] = reader.next_frame();
        out["tiles"] = tiles;
        return out;
      },
      py::arg("map_dir"),
      R"(A tile map folder: {"complete", "next_frame", "tiles": [{"x", "y", "points" (N x 3, map
frame, metres), "normals", "colors" (N x 3 uint8), "counts" (points per voxel)}]}.)");
}

}  // namespace urbanmvs::python
