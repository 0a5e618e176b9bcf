// PatchMatch on a sequence (or a range of its frames), optionally seeded from numpy arrays.
#include <pybind11/stl.h>

#include "common.h"
#include "urbanmvs/core/maps.h"
#include "urbanmvs/pipeline/reconstructor.h"
#include "urbanmvs/sensors/sample_provider.h"

namespace urbanmvs::python {
namespace {

// One frame's samples from an N x 3 (u, v, depth) or N x 4 (+ confidence) array.
SparseDepth ToSamples(const py::handle& value, size_t frame) {
  const auto a = py::array_t<float, py::array::c_style | py::array::forcecast>::ensure(value);
  if (!a || a.ndim() != 2 || (a.shape(1) != 3 && a.shape(1) != 4)) {
    throw py::value_error("seeds[" + std::to_string(frame) +
                          "]: expected an N x 3 (u, v, depth) or N x 4 (u, v, depth, "
                          "confidence) array");
  }
  const int cols = static_cast<int>(a.shape(1));
  SparseDepth samples(a.shape(0));
  const float* p = a.data();
  for (size_t i = 0; i < samples.size(); ++i, p += cols) {
    samples[i].u = p[0];
    samples[i].v = p[1];
    samples[i].depth = p[2];
    if (cols == 4) samples[i].confidence = p[3];
  }
  return samples;
}

py::list RunPatchMatch(const Sequence& sequence, const py::object& config,
                       const py::object& backend, const py::object& frames, const py::object& seeds,
                       bool seeds_fallback) {
  pipeline::ReconstructOptions options = ReadOptions(config, "", backend);
  options.seeds = nullptr;  // seeds come from `seeds` only
  int begin = 0, end = sequence.size();
  if (!frames.is_none()) {
    const auto range = frames.cast<std::pair<int, int>>();
    begin = range.first;
    end = range.second;
    if (begin < 0 || end > sequence.size() || begin >= end) {
      throw py::value_error("frames: (begin, end) must satisfy 0 <= begin < end <= " +
                            std::to_string(sequence.size()));
    }
  }
  const Sequence part = pipeline::SubSequence(sequence, begin, end);

  if (!seeds.is_none()) {
    const py::sequence list = seeds.cast<py::sequence>();
    if (static_cast<int>(list.size()) != sequence.size()) {
      throw py::value_error("seeds: one entry per frame of the sequence (" +
                            std::to_string(sequence.size()) +
                            "), None for an unseeded frame; got " + std::to_string(list.size()));
    }
    std::vector<SparseDepth> samples(part.size());
    for (int i = begin; i < end; ++i) {
      if (!list[i].is_none()) samples[i - begin] = ToSamples(list[i], i);
    }
    sensors::SampleSeedOptions seed_options;
    seed_options.fall_back_to_seeds = seeds_fallback;
    options.seeds = sensors::MakeSampleSeedProvider(std::move(samples), seed_options);
  }

  const pipeline::Reconstructor reconstructor(options);  // bad options: ValueError
  std::vector<DepthNormalMaps> maps(part.size());
  {
    py::gil_scoped_release release;
    reconstructor.Estimate(part, [&](int i, DepthNormalMaps&& m) { maps[i] = std::move(m); });
  }
  py::list out;
  for (DepthNormalMaps& m : maps) {
    out.append(m.empty() ? py::none() : py::cast(std::move(m)));
  }
  return out;
}

}  // namespace

void BindDepth(py::module_& m) {
  py::class_<DepthNormalMaps>(m, "DepthMaps", "PatchMatch's result for one frame (numpy views).")
      .def_property_readonly("width", &DepthNormalMaps::width)
      .def_property_readonly("height", &DepthNormalMaps::height)
      .def_property_readonly(
          "depth",
          [](py::object self) { return View(self.cast<const DepthNormalMaps&>().depth, self); },
          "H x W float32 z-depth, metres (0 = none)")
      .def_property_readonly(
          "normal",
          [](py::object self) { return View(self.cast<const DepthNormalMaps&>().normal, self); },
          "H x W x 3 float32 unit normals, camera frame")
      .def_property_readonly(
          "cost",
          [](py::object self) { return View(self.cast<const DepthNormalMaps&>().cost, self); },
          "H x W float32 matching cost, 1 - NCC in [0, 2]")
      .def_property_readonly(
          "confidence",
          [](py::object self) {
            return View(self.cast<const DepthNormalMaps&>().confidence, self);
          },
          "H x W float32 in [0, 1]");

  m.def("patch_match", &RunPatchMatch, py::arg("sequence"), py::arg("config") = py::none(),
        py::arg("backend") = py::none(), py::arg("frames") = py::none(),
        py::arg("seeds") = py::none(), py::arg("seeds_fallback") = false,
        R"(PatchMatch MVS (with the refiner when patch_match.refine is on) over the sequence.

config: None, a YAML path or a dict of sections (patch_match:, refine:; configs/default.yaml).
backend: 'cpu' or 'cuda' (overrides the config).
frames: (begin, end) positions to reconstruct (the others are not read).
seeds: one entry per frame of the sequence: None or an N x 3 (u, v, depth) / N x 4 (+ confidence)
    array in that frame's pixels, rasterized as Delaunay triangle planes.
seeds_fallback: where PatchMatch's result is unreliable, take the seeds' interpolation (right for
    a dense, accurate sensor such as LiDAR; wrong for a few hundred keypoints).
Returns one DepthMaps per frame of the range (None for a frame without usable source views).)");
}

}  // namespace urbanmvs::python
