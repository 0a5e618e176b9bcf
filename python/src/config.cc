#include <pybind11/stl.h>

#include "common.h"

namespace urbanmvs::python {

io::Config ToConfig(const py::object& config) {
  if (config.is_none()) return io::Config();
  if (py::isinstance<py::dict>(config)) {
    // JSON is YAML: the dict goes through the same reader (and its errors) as a file.
    const std::string text = py::module_::import("json").attr("dumps")(config).cast<std::string>();
    return io::Config::FromString(text, "config dict");
  }
  const std::string path = py::str(py::module_::import("os").attr("fspath")(config));
  return io::Config::Load(path);
}

void ReadBackend(const py::object& backend, mvs::Backend* out) {
  if (backend.is_none()) return;
  const std::string name = backend.cast<std::string>();
  if (!mvs::FromString(name, out))
    throw py::value_error("backend: expected 'cpu' or 'cuda', got '" + name + "'");
}

pipeline::ReconstructOptions ReadOptions(const py::object& config, const std::string& seeds,
                                         const py::object& backend) {
  const io::Config c = ToConfig(config);
  pipeline::ReconstructOptions o = pipeline::ReadReconstructOptions(c, seeds);
  c.CheckNoUnusedKeys(pipeline::ConfigSections());
  ReadBackend(backend, &o.patch_match.backend);
  return o;
}

}  // namespace urbanmvs::python
