#include "urbanmvs/refine/graph_refiner.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "solver.h"
#include "urbanmvs/core/error.h"
#include "urbanmvs/core/log.h"

namespace urbanmvs::refine {
namespace {

std::string Source(int frame, int level) {
  return StrCat("refiner input (frame ", frame, ", level ", level, ")");
}

void CheckRange(const std::string& source, float min_depth, float max_depth) {
  if (!(min_depth > 0.f) || !(max_depth > min_depth) || !std::isfinite(max_depth)) {
    throw InputError(source, StrCat("depth range [", min_depth, ", ", max_depth,
                                    "] is not a finite range with 0 < min_depth < max_depth"));
  }
}

impl::LevelParams MakeParams(const RefinerOptions& o, int width, int height, float fx, float fy,
                             float cx, float cy, float min_depth, float max_depth) {
  impl::LevelParams p;
  p.width = width;
  p.height = height;
  p.fx = fx;
  p.fy = fy;
  p.cx = cx;
  p.cy = cy;
  p.min_depth = min_depth;
  p.max_depth = max_depth;
  p.rho_min = 1.f / max_depth;
  p.rho_max = 1.f / min_depth;
  p.window_radius = o.window_size / 2;
  p.patch_radius = o.patch_size / 2;
  p.max_degree = o.max_neighbors;
  p.inv_two_sigma_intensity2 = 1.f / (2.f * o.sigma_intensity * o.sigma_intensity);
  p.inv_two_sigma_spatial2 = 1.f / (2.f * o.sigma_spatial * o.sigma_spatial);
  p.min_log_weight = o.min_relative_weight > 0.f ? std::log(o.min_relative_weight)
                                                 : -std::numeric_limits<float>::infinity();
  p.lambda = o.lambda;
  p.gamma = o.gamma;
  p.gradient_step_scale = o.gradient_step_scale;
  return p;
}

RefineReport ToReport(const internal::SolveStats& s, int width, int height, int iterations) {
  RefineReport r;
  r.width = width;
  r.height = height;
  r.iterations = iterations;
  r.computed = s.valid;
  r.nodes = s.nodes;
  r.edges = s.edges;
  r.initial_energy = s.initial_energy;
  r.final_energy = s.final_energy;
  return r;
}

}  // namespace

struct GraphRefiner::Impl {
  RefinerOptions options;
  std::unique_ptr<internal::Solver> solver;
};

GraphRefiner::GraphRefiner(const RefinerOptions& options) : impl_(std::make_unique<Impl>()) {
  std::string error;
  if (!options.Check(&error)) throw std::invalid_argument("RefinerOptions: " + error);
  impl_->options = options;
  impl_->solver = options.backend == mvs::Backend::kCuda
                      ? internal::CreateCudaSolver()
                      : internal::CreateCpuSolver(options.num_threads);
}

GraphRefiner::~GraphRefiner() = default;

const RefinerOptions& GraphRefiner::options() const { return impl_->options; }

void GraphRefiner::Refine(mvs::LevelMaps& maps) { RefineWithReport(maps); }

bool GraphRefiner::RefineOnDevice(const mvs::DeviceLevelMaps& maps) {
  return RefineOnDeviceWithReport(maps, nullptr);
}

RefineReport GraphRefiner::RefineWithReport(mvs::LevelMaps& maps) {
  const std::string source = Source(maps.frame, maps.level);
  if (maps.image == nullptr || maps.depth == nullptr || maps.normal == nullptr ||
      maps.cost == nullptr) {
    throw InputError(source, "image, depth, normal and cost maps are all required");
  }
  const int w = maps.depth->width(), h = maps.depth->height();
  std::string camera_error;
  if (!maps.camera.Check(&camera_error)) throw InputError(source, "camera: " + camera_error);
  if (maps.camera.width != w || maps.camera.height != h) {
    throw InputError(source, StrCat("depth map is ", w, "x", h, " but the camera is ",
                                    maps.camera.width, "x", maps.camera.height));
  }
  if (maps.depth->channels() != 1 || !maps.normal->SameShape(*maps.depth) ||
      maps.normal->channels() != 3 || !maps.cost->SameShape(*maps.depth) ||
      maps.cost->channels() != 1 || !maps.image->SameShape(*maps.depth)) {
    throw InputError(source, "depth (1 channel), normal (3), cost (1) and image must all be " +
                                 StrCat(w, "x", h));
  }
  CheckRange(source, maps.min_depth, maps.max_depth);
  const RefinerOptions& o = impl_->options;
  const ImageU8 grey = maps.image->channels() == 1 ? ImageU8() : ToGrey(*maps.image);
  const ImageU8& guide = maps.image->channels() == 1 ? *maps.image : grey;

  const size_t n = static_cast<size_t>(w) * h;
  std::vector<impl::Plane> planes(n);
  for (size_t i = 0; i < n; ++i) {
    const float* nrm = maps.normal->data() + 3 * i;
    planes[i] = {nrm[0], nrm[1], nrm[2], maps.depth->data()[i]};
  }
  internal::SolveInput in;
  in.params = MakeParams(o, w, h, static_cast<float>(maps.camera.fx),
                         static_cast<float>(maps.camera.fy), static_cast<float>(maps.camera.cx),
                         static_cast<float>(maps.camera.cy), maps.min_depth, maps.max_depth);
  in.planes = planes.data();
  in.costs = maps.cost->data();
  in.image = guide.data();
  in.image_pitch = w;
  in.schedule = internal::IterationSchedule(o.num_iterations, o.step_first, o.step_last);
  const internal::SolveStats stats = impl_->solver->Solve(in, o.report_energy);
  // Nodes (input depth > 0 and finite) get the refined plane; the other pixels keep theirs.
  for (size_t i = 0; i < n; ++i) {
    const float d = maps.depth->data()[i];
    if (!(d > 0.f) || !std::isfinite(d)) continue;
    maps.depth->data()[i] = planes[i].depth;
    float* nrm = maps.normal->data() + 3 * i;
    nrm[0] = planes[i].nx;
    nrm[1] = planes[i].ny;
    nrm[2] = planes[i].nz;
  }
  return ToReport(stats, w, h, o.num_iterations);
}

bool GraphRefiner::RefineOnDeviceWithReport(const mvs::DeviceLevelMaps& maps,
                                            RefineReport* report) {
  const RefinerOptions& o = impl_->options;
  if (o.backend != mvs::Backend::kCuda) return false;
  const std::string source = Source(maps.frame, maps.level);
  if (maps.planes == nullptr || maps.costs == nullptr || maps.image == nullptr) {
    throw InputError(source, "device planes, costs and image are all required");
  }
  if (maps.width <= 0 || maps.height <= 0 || maps.image_pitch < maps.width) {
    throw InputError(source, StrCat("bad size ", maps.width, "x", maps.height, " (image pitch ",
                                    maps.image_pitch, ")"));
  }
  if (!(maps.fx > 0.f) || !(maps.fy > 0.f) || !std::isfinite(maps.cx) || !std::isfinite(maps.cy)) {
    throw InputError(source, "intrinsics must be finite with positive focal lengths");
  }
  CheckRange(source, maps.min_depth, maps.max_depth);
  internal::SolveInput in;
  in.params = MakeParams(o, maps.width, maps.height, maps.fx, maps.fy, maps.cx, maps.cy,
                         maps.min_depth, maps.max_depth);
  in.planes = reinterpret_cast<impl::Plane*>(maps.planes);
  in.costs = maps.costs;
  in.image = maps.image;
  in.image_pitch = maps.image_pitch;
  in.device_memory = true;
  in.stream = maps.stream;
  const bool want = o.report_energy && report != nullptr;
  in.schedule = internal::IterationSchedule(o.num_iterations, o.step_first, o.step_last);
  const internal::SolveStats stats = impl_->solver->Solve(in, want);
  if (report != nullptr) *report = ToReport(stats, maps.width, maps.height, o.num_iterations);
  return true;
}

}  // namespace urbanmvs::refine
