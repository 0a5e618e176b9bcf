// What the binding files share: numpy views of the library's images, copies of numpy arrays into
// them, and configs from Python values.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <algorithm>
#include <string>
#include <vector>

#include "urbanmvs/core/image.h"
#include "urbanmvs/io/config.h"
#include "urbanmvs/mvs/patch_match_options.h"
#include "urbanmvs/pipeline/reconstruct_options.h"

namespace urbanmvs::python {

namespace py = pybind11;

// A numpy view of `image` (H x W, or H x W x C for C > 1) that keeps `owner` alive: no copy. A null
// `owner` (py::handle()) gives a copy.
template <class T>
py::array_t<T> View(const Image<T>& image, py::handle owner) {
  std::vector<py::ssize_t> shape = {image.height(), image.width()};
  std::vector<py::ssize_t> strides = {
      static_cast<py::ssize_t>(sizeof(T)) * image.width() * image.channels(),
      static_cast<py::ssize_t>(sizeof(T)) * image.channels()};
  if (image.channels() > 1) {
    shape.push_back(image.channels());
    strides.push_back(sizeof(T));
  }
  return py::array_t<T>(shape, strides, const_cast<T*>(image.data()), owner);
}

// A copy of a 2-D (H x W) or 3-D (H x W x C) array as an image; `what` names it in errors.
template <class T>
Image<T> ToImage(const py::array& array, const char* what) {
  const auto a = py::array_t<T, py::array::c_style | py::array::forcecast>::ensure(array);
  if (!a || (a.ndim() != 2 && a.ndim() != 3)) {
    throw py::value_error(std::string(what) + ": expected an H x W or H x W x C array");
  }
  const int h = static_cast<int>(a.shape(0)), w = static_cast<int>(a.shape(1));
  const int c = a.ndim() == 3 ? static_cast<int>(a.shape(2)) : 1;
  Image<T> image(w, h, c);
  std::copy(a.data(), a.data() + a.size(), image.data());
  return image;
}

// A config from a Python value: None (every default), a path to a YAML file, or a dict of sections
// ({"patch_match": {"backend": "cpu"}}, keys as in configs/default.yaml).
io::Config ToConfig(const py::object& config);

// `backend` ("cpu", "cuda"; None keeps *out) into *out; ValueError for another name.
void ReadBackend(const py::object& backend, mvs::Backend* out);

// The pipeline's options from a Python config (ToConfig; unknown keys are an InputError), the seed
// provider `seeds` ("" = the config's seeds.provider) and `backend` (ReadBackend). Not checked:
// pipeline::Reconstructor does that.
pipeline::ReconstructOptions ReadOptions(const py::object& config, const std::string& seeds,
                                         const py::object& backend);

}  // namespace urbanmvs::python
