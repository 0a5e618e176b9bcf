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

}  // namespace urbanmvs::python
