// The Reconstructor: seeds -> PatchMatch -> refiner -> fusion -> tile map, with Python callbacks.
#include <pybind11/functional.h>
#include <pybind11/stl.h>

#include <atomic>
#include <memory>

#include "common.h"
#include "urbanmvs/pipeline/reconstructor.h"

namespace urbanmvs::python {
namespace {

py::dict Report(const pipeline::ReconstructReport& r) {
  py::dict d;
  d["frames"] = r.frames;
  d["first_fused"] = r.first_fused;
  d["fused_frames"] = r.fused_frames;
  d["reconstructed_frames"] = r.patch_match.frames;
  d["skipped_frames"] = r.patch_match.skipped_frames;
  d["cancelled"] = r.cancelled;
  d["complete"] = r.complete;
  d["points"] = r.points;
  d["voxels"] = r.map.voxels;
  d["tiles"] = r.tiles;
  d["patch_match_seconds"] = r.patch_match.total;
  d["fusion_seconds"] = r.fusion_seconds;
  return d;
}

// A Python callback of the run, called with the GIL from whichever thread retires the frame.
// Ctrl-C (a pending signal) stops the run at the next frame like an exception of the callback.
template <class F>
auto WithGil(F&& f) {
  py::gil_scoped_acquire gil;
  if (PyErr_CheckSignals() != 0) throw py::error_already_set();
  return f();
}

// Reconstructor::Run over a Sequence or a Recording, with the Python callbacks.
template <class Input>
py::dict RunWithCallbacks(pipeline::Reconstructor& r, const Input& input, const std::string& name,
                          const std::string& map_dir, bool resume, const py::object& progress,
                          const py::object& on_depth, const py::object& on_points) {
  std::atomic<bool> cancel{false};
  pipeline::ReconstructCallbacks cb;
  cb.cancel = &cancel;
  cb.on_progress = [&](int done, int total) {
    WithGil([&] {
      if (!progress.is_none() && progress(done, total).is(py::bool_(false))) cancel = true;
      return 0;
    });
  };
  if (!on_depth.is_none()) {
    cb.on_depth = [&](int frame, const DepthNormalMaps& maps) {
      WithGil([&] { return on_depth(frame, py::cast(maps)); });  // a copy for Python
    };
  }
  if (!on_points.is_none()) {
    cb.on_points = [&](const PointCloud& cloud) {
      WithGil([&] {
        const py::ssize_t n = static_cast<py::ssize_t>(cloud.size());
        py::array_t<float> points({n, py::ssize_t{3}});
        if (n > 0) std::memcpy(points.mutable_data(), cloud.points[0].data(), n * 12);
        return on_points(points);
      });
    };
  }
  pipeline::ReconstructReport report;
  {
    py::gil_scoped_release release;
    report = r.Run(input, map_dir, name, resume, cb);
  }
  return Report(report);
}

constexpr const char* kRunDoc = R"(Reconstructs the frames into map_dir; returns a report dict.

source: the name kept in run.txt (default: the frames' source).
resume: continue the folder's last checkpoint (the same frames).
progress(done, total): after each frame; return False to stop (the map checkpoints and resumes).
on_depth(frame, DepthMaps): each frame's maps before fusion.
on_points(N x 3 array): the points fusion releases, world frame.
An exception in a callback (or Ctrl-C) stops the run and propagates; the map keeps its last
checkpoint.)";

}  // namespace

void BindPipeline(py::module_& m) {
  py::class_<pipeline::Recording>(m, "Recording",
                                  "A dataset as a run reads it (Reconstructor.open): cameras and "
                                  "poses in memory, each image read when PatchMatch reaches its "
                                  "frame.")
      .def("__len__", &pipeline::Recording::size)
      .def_property_readonly(
          "reads_on_demand", [](const pipeline::Recording& r) { return r.frames != nullptr; },
          "False where the seed provider needs every image up front (stereo, tracked_keypoints).")
      .def_property_readonly("source",
                             [](const pipeline::Recording& r) { return r.sensors.source; });

  py::class_<pipeline::Reconstructor>(m, "Reconstructor",
                                      R"(The whole pipeline into a tile map folder.

    r = urbanmvs.Reconstructor("configs/kitti.yaml", seeds="lidar", backend="cpu")
    recording = r.open("kitti/sequences/04")  # or r.load(...): every image in memory
    report = r.run(recording, "map_04", progress=lambda done, total: print(done, total))
)")
      .def(py::init([](const py::object& config, const std::string& seeds,
                       const py::object& backend) {
             // Bad options: std::invalid_argument, which pybind11 raises as ValueError.
             return std::make_unique<pipeline::Reconstructor>(ReadOptions(config, seeds, backend));
           }),
           py::arg("config") = py::none(), py::arg("seeds") = "", py::arg("backend") = py::none(),
           "config: None, a YAML path or a dict of sections; seeds: a provider name (none, lidar, "
           "stereo, keypoints, tracked_keypoints) overriding seeds.provider; backend: 'cpu' or "
           "'cuda'.")
      .def_property_readonly(
          "config", [](const pipeline::Reconstructor& r) { return pipeline::ToYaml(r.options()); },
          "The options the reconstructor runs with, as a config (YAML text; it reads back).")
      .def(
          "load",
          [](const pipeline::Reconstructor& r, const std::string& path, bool load_images) {
            py::gil_scoped_release release;
            return r.Load(path, load_images);
          },
          py::arg("path"), py::arg("load_images") = true,
          "The dataset's frames with what the run needs (scans, the stereo partner).")
      .def(
          "open",
          [](const pipeline::Reconstructor& r, const std::string& path) {
            py::gil_scoped_release release;
            return r.Open(path);
          },
          py::arg("path"),
          "The dataset read on demand: the images a run holds do not grow with the drive.")
      .def(
          "run",
          [](pipeline::Reconstructor& r, const Sequence& sequence, const std::string& map_dir,
             const py::object& source, bool resume, const py::object& progress,
             const py::object& on_depth, const py::object& on_points) {
            const std::string name =
                source.is_none() ? sequence.source : source.cast<std::string>();
            return RunWithCallbacks(r, sequence, name, map_dir, resume, progress, on_depth,
                                    on_points);
          },
          py::arg("sequence"), py::arg("map_dir"), py::arg("source") = py::none(),
          py::arg("resume") = false, py::arg("progress") = py::none(),
          py::arg("on_depth") = py::none(), py::arg("on_points") = py::none(), kRunDoc)
      .def(
          "run",
          [](pipeline::Reconstructor& r, const pipeline::Recording& recording,
             const std::string& map_dir, const py::object& source, bool resume,
             const py::object& progress, const py::object& on_depth, const py::object& on_points) {
            const std::string name =
                source.is_none() ? recording.sensors.source : source.cast<std::string>();
            return RunWithCallbacks(r, recording, name, map_dir, resume, progress, on_depth,
                                    on_points);
          },
          py::arg("recording"), py::arg("map_dir"), py::arg("source") = py::none(),
          py::arg("resume") = false, py::arg("progress") = py::none(),
          py::arg("on_depth") = py::none(), py::arg("on_points") = py::none(), kRunDoc);
}

}  // namespace urbanmvs::python
