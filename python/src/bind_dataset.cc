// Datasets: frames (image, camera, pose), the stereo partner, LiDAR scans; the synthetic street.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "common.h"
#include "urbanmvs/io/dataset.h"
#include "urbanmvs/io/kitti_odometry.h"
#include "urbanmvs/sim/synthetic_street.h"
#include "urbanmvs/studies/seed_study.h"  // DownsampleSequence

namespace urbanmvs::python {
namespace {

const Frame& At(const std::vector<Frame>& frames, py::ssize_t i, const char* what) {
  const py::ssize_t n = static_cast<py::ssize_t>(frames.size());
  if (i < 0) i += n;
  if (i < 0 || i >= n) throw py::index_error(std::string(what) + " index out of range");
  return frames[i];
}

}  // namespace

void BindDataset(py::module_& m) {
  py::class_<Frame>(m, "Frame", "One camera image with its intrinsics and pose.")
      .def_readonly("index", &Frame::index, "position in the recording (file number)")
      .def_readonly("name", &Frame::name, "image file name")
      .def_readonly("timestamp", &Frame::timestamp, "seconds")
      .def_property_readonly("width", [](const Frame& f) { return f.camera.width; })
      .def_property_readonly("height", [](const Frame& f) { return f.camera.height; })
      .def_property_readonly(
          "K", [](const Frame& f) { return f.camera.K(); },
          "3 x 3 intrinsic matrix (pixel centres at integer coordinates)")
      .def_property_readonly(
          "pose", [](const Frame& f) { return f.T_world_camera.matrix(); }, "4 x 4 T_world_camera")
      .def_property_readonly(
          "image", [](py::object self) { return View(self.cast<const Frame&>().image, self); },
          "H x W (grey) or H x W x 3 (RGB) uint8 view, no copy")
      .def_property_readonly(
          "mask",
          [](py::object self) -> py::object {
            const Frame& f = self.cast<const Frame&>();
            if (!f.HasMask()) return py::none();
            return View(f.mask, self);
          },
          "H x W uint8 (0 = ignored pixel), or None")
      .def("__repr__", [](const Frame& f) {
        return "<urbanmvs.Frame " + std::to_string(f.index) + " " + f.name + " " +
               std::to_string(f.camera.width) + "x" + std::to_string(f.camera.height) + ">";
      });

  py::class_<Sequence>(m, "Sequence",
                       "Frames in time order, with optional stereo partners and scans.")
      .def("__len__", &Sequence::size)
      .def(
          "__getitem__",
          [](const Sequence& s, py::ssize_t i) -> const Frame& { return At(s.frames, i, "frame"); },
          py::return_value_policy::reference_internal)
      .def(
          "__iter__",
          [](const Sequence& s) { return py::make_iterator(s.frames.begin(), s.frames.end()); },
          py::keep_alive<0, 1>())
      .def_readonly("source", &Sequence::source)
      .def_property_readonly("has_right", &Sequence::HasRight)
      .def_property_readonly("has_scans", &Sequence::HasScans)
      .def(
          "right",
          [](const Sequence& s, py::ssize_t i) -> const Frame& {
            return At(s.right_frames, i, "right frame");
          },
          py::return_value_policy::reference_internal, "the stereo partner of frame i")
      .def(
          "scan",
          [](py::object self, py::ssize_t i) {
            const Sequence& s = self.cast<const Sequence&>();
            const py::ssize_t n = static_cast<py::ssize_t>(s.scans.size());
            if (i < 0) i += n;
            if (i < 0 || i >= n) throw py::index_error("scan index out of range (scans loaded?)");
            const std::vector<Eigen::Vector4f>& p = s.scans[i].points;
            return py::array_t<float>({static_cast<py::ssize_t>(p.size()), py::ssize_t{4}},
                                      {static_cast<py::ssize_t>(sizeof(Eigen::Vector4f)),
                                       static_cast<py::ssize_t>(sizeof(float))},
                                      p.empty() ? nullptr : const_cast<float*>(p[0].data()), self);
          },
          "N x 4 float32 view (x, y, z, reflectance) of frame i's scan, LiDAR frame")
      .def_property_readonly(
          "T_camera_lidar", [](const Sequence& s) { return s.T_camera_lidar.matrix(); },
          "4 x 4: LiDAR points into the reference camera");

  m.def(
      "read_dataset",
      [](const std::string& path, int first_frame, int last_frame, int step, int camera,
         bool load_images, bool grey, bool load_right, bool load_scans) {
        io::DatasetOptions o;
        o.first_frame = first_frame;
        o.last_frame = last_frame;
        o.step = step;
        o.camera = camera;
        o.load_images = load_images;
        o.grey = grey;
        o.load_right = load_right;
        o.load_scans = load_scans;
        if (std::string error; !o.Check(&error)) throw py::value_error("dataset." + error);
        py::gil_scoped_release release;
        return io::ReadDataset(path, o);
      },
      py::arg("path"), py::arg("first_frame") = 0, py::arg("last_frame") = -1, py::arg("step") = 1,
      py::arg("camera") = 2, py::arg("load_images") = true, py::arg("grey") = false,
      py::arg("load_right") = false, py::arg("load_scans") = false,
      "Reads a KITTI odometry / raw recording or a COLMAP model (the format is recognised).");

  m.def(
      "write_kitti_odometry",
      [](const Sequence& sequence, const std::string& dir) {
        py::gil_scoped_release release;
        io::WriteKittiOdometry(dir, sequence);
      },
      py::arg("sequence"), py::arg("dir"),
      "Writes the sequence as a KITTI odometry folder (calib.txt, poses, times, image_2/, and "
      "image_3/ with a stereo partner) that read_dataset and Reconstructor.open read back.");

  m.def(
      "downsample",
      [](const Sequence& sequence, int factor) {
        py::gil_scoped_release release;
        return studies::DownsampleSequence(sequence, factor);  // another factor: ValueError
      },
      py::arg("sequence"), py::arg("factor"),
      "The sequence at 1 / factor resolution (1, 2, 4 or 8): images, masks, stereo partners and "
      "cameras; poses and scans kept. For CPU runs.");

  m.def(
      "synthetic_street",
      [](int width, int height, int frames) {
        sim::SyntheticStreetOptions o;
        o.width = width;
        o.height = height;
        o.num_frames = frames;
        sim::SyntheticStreet street = [&] {
          py::gil_scoped_release release;
          return sim::GenerateStreet(o);
        }();
        py::list depth;
        for (const ImageF& d : street.depth) depth.append(View(d, py::handle()));  // a copy
        return py::make_tuple(py::cast(std::move(street.sequence)), depth);
      },
      py::arg("width") = 416, py::arg("height") = 128, py::arg("frames") = 8,
      "The built-in synthetic street: (Sequence with stereo partners and scans, list of exact "
      "depth maps).");
}

}  // namespace urbanmvs::python
