// import urbanmvs: the SDK's engine for Python (datasets, PatchMatch, seeds, the Reconstructor,
// maps, metrics). Errors keep the library's message: InputError (bad files, bad config values) is
// urbanmvs.InputError, a ValueError; UnsupportedError (e.g. the CUDA backend without a GPU) is
// urbanmvs.UnsupportedError, a RuntimeError; bad options (std::invalid_argument) raise ValueError.
#include "common.h"
#include "urbanmvs/core/error.h"

namespace urbanmvs::python {
void BindDataset(py::module_& m);
void BindDepth(py::module_& m);
void BindPipeline(py::module_& m);
void BindMap(py::module_& m);
void BindEval(py::module_& m);
}  // namespace urbanmvs::python

PYBIND11_MODULE(urbanmvs, m) {
  namespace py = pybind11;
  using namespace urbanmvs::python;
  m.doc() =
      "UrbanMVS: dense 3D maps of streets from camera sequences, with LiDAR, stereo or keypoint "
      "seeds.";
  py::register_exception<urbanmvs::InputError>(m, "InputError", PyExc_ValueError);
  py::register_exception<urbanmvs::UnsupportedError>(m, "UnsupportedError", PyExc_RuntimeError);
  BindDataset(m);
  BindDepth(m);
  BindPipeline(m);
  BindMap(m);
  BindEval(m);
}
