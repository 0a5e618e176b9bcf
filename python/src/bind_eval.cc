// The KITTI depth metrics, LiDAR ground truth (docs/PROTOCOL.md) and the seed study.
#include <pybind11/functional.h>
#include <pybind11/stl.h>

#include <memory>

#include "common.h"
#include "urbanmvs/eval/depth_metrics.h"
#include "urbanmvs/eval/lidar_ground_truth.h"
#include "urbanmvs/pipeline/config_sections.h"
#include "urbanmvs/refine/graph_refiner.h"
#include "urbanmvs/studies/seed_study.h"

namespace urbanmvs::python {
namespace {

py::dict Metrics(const eval::DepthMetrics& m) {
  py::dict d;
  d["abs_rel"] = m.abs_rel;
  d["sq_rel"] = m.sq_rel;
  d["rmse"] = m.rmse;
  d["rmse_log"] = m.rmse_log;
  d["delta1"] = m.delta1;
  d["delta2"] = m.delta2;
  d["delta3"] = m.delta3;
  d["completeness"] = m.completeness;
  d["num_gt"] = m.num_gt;
  d["num_evaluated"] = m.num_evaluated;
  return d;
}

py::dict Run(const studies::SeedStudyRun& r) {
  py::dict d = Metrics(r.metrics);
  d["provider"] = r.provider;
  d["method"] = r.method;
  d["count"] = r.requested_count;
  d["noise_percent"] = r.noise_percent;
  d["seeds_per_frame"] = r.mean_samples;
  d["seeded_fraction"] = r.mean_seeded_fraction;
  d["abs_rel_seeded"] = r.abs_rel_seeded;
  d["seed_abs_rel"] = r.seed_abs_rel;
  d["abs_rel_unseeded"] = r.abs_rel_unseeded;
  d["frames"] = r.frames;
  d["seconds"] = r.seconds;
  return d;
}

}  // namespace

void BindEval(py::module_& m) {
  m.def(
      "depth_metrics",
      [](const py::array& pred, const py::array& gt, const py::object& mask, double min_depth,
         double max_depth) {
        eval::EvalOptions o;
        o.min_depth = min_depth;
        o.max_depth = max_depth;
        const ImageU8 mask_image = mask.is_none() ? ImageU8() : ToImage<uint8_t>(mask, "mask");
        return Metrics(eval::ComputeDepthMetrics(ToImage<float>(pred, "pred"),
                                                 ToImage<float>(gt, "gt"), o, mask_image));
      },
      py::arg("pred"), py::arg("gt"), py::arg("mask") = py::none(), py::arg("min_depth") = 1e-3,
      py::arg("max_depth") = 80.0,
      "KITTI depth metrics of pred against gt (H x W metres, 0 = none) over the ground-truth "
      "pixels that have a prediction; mask == 0 pixels are ignored.");

  m.def(
      "lidar_depth",
      [](const Sequence& sequence, int frame, bool occlusion_filter) {
        if (frame < 0 || frame >= static_cast<int>(sequence.scans.size()))
          throw py::index_error("lidar_depth: no scan for frame " + std::to_string(frame));
        const Frame& f = sequence.frames[frame];
        ImageF depth =
            eval::ProjectLidarDepth(sequence.scans[frame], sequence.T_camera_lidar, f.camera);
        if (occlusion_filter)
          depth = eval::OcclusionFilter(depth, eval::ScaledOcclusionWindow(f.camera.fx));
        return View(depth, py::handle());  // a copy
      },
      py::arg("sequence"), py::arg("frame"), py::arg("occlusion_filter") = true,
      "The frame's scan as a sparse H x W depth image (nearest point per pixel, 0.1-80 m), with "
      "the ground truth's occlusion filter (docs/PROTOCOL.md).");

  m.def(
      "seed_study",
      [](const Sequence& sequence, const std::vector<std::string>& providers,
         const std::vector<int>& counts, double seed_fraction, const py::object& config,
         const py::object& backend, const py::object& progress) {
        const io::Config c = ToConfig(config);
        studies::SeedStudyOptions study;
        refine::RefinerOptions refine_options;
        c.Read("patch_match", &study.patch_match);
        c.Read("refine", &refine_options);
        c.Read("seed_study", &study);
        std::vector<studies::StudyProvider> list;
        for (const std::string& name : providers)
          list.push_back({name, sensors::CreateSeedProvider(name, c)});
        c.CheckNoUnusedKeys(pipeline::ConfigSections());
        ReadBackend(backend, &study.patch_match.backend);
        study.counts = counts;
        study.seed_fraction = seed_fraction;
        refine_options.backend = study.patch_match.backend;
        std::string error;
        if (!study.Check(&error)) throw py::value_error(error);
        if (!refine_options.Check(&error)) throw py::value_error("refine." + error);
        std::unique_ptr<refine::GraphRefiner> refiner;
        if (study.patch_match.refine) {
          refiner = std::make_unique<refine::GraphRefiner>(refine_options);
          study.refiner = refiner.get();
        }
        std::vector<studies::SeedStudyRun> runs;
        {
          py::gil_scoped_release release;
          runs = studies::RunSeedStudy(sequence, list, study, [&](const studies::SeedStudyRun& r) {
            py::gil_scoped_acquire gil;
            if (PyErr_CheckSignals() != 0) throw py::error_already_set();
            if (!progress.is_none()) progress(Run(r));
          });
        }
        py::list out;
        for (const studies::SeedStudyRun& r : runs) out.append(Run(r));
        return out;
      },
      py::arg("sequence"), py::arg("providers") = std::vector<std::string>{"lidar"},
      py::arg("counts") = std::vector<int>{0, 300, -1}, py::arg("seed_fraction") = 0.05,
      py::arg("config") = py::none(), py::arg("backend") = py::none(),
      py::arg("progress") = py::none(),
      R"(The seed study: each frame's scan split into seeds (seed_fraction of its pixels) and the
evaluation pixels; one unseeded run (count 0), then per provider and count a seeded PatchMatch run
followed by the same seeds alone ("seeds_only"), all scored on the evaluation pixels. counts: seeds
per frame, -1 = all. Returns one dict per run (metrics, provider, method, count, ...); progress(run)
after each.)");
}

}  // namespace urbanmvs::python
