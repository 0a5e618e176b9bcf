#include "urbanmvs/fusion/streaming_fusion.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstring>
#include <deque>
#include <stdexcept>

#include "byte_codec.h"
#include "frame_check.h"
#include "impl/fusion_impl.h"
#include "urbanmvs/core/error.h"
#include "urbanmvs/core/log.h"
#include "urbanmvs/core/parallel.h"
#include "urbanmvs/core/timer.h"
#include "urbanmvs/hd/conversions.h"

namespace urbanmvs::fusion {
namespace {

constexpr char kStateMagic[8] = {'U', 'M', 'V', 'S', 'F', 'U', 'S', '1'};
constexpr uint32_t kStateVersion = 1;
const char* const kStateSource = "fusion state";
constexpr double kPi = 3.14159265358979323846;

using hd::ToIntrinsics;
using hd::ToRigid;

// A frame in the window: what fusion needs of it, and which of its pixels are already in the cloud.
struct WindowFrame {
  int id = 0;
  std::string name;
  PinholeCamera camera;
  Pose T_world_camera = Pose::Identity();
  ImageF depth;   // 0 = not usable (no estimate, masked, outside the depth/cost limits)
  ImageF normal;  // camera frame
  ImageU8 color;  // empty, grey or RGB
  ImageU8 used;   // 1 = part of an emitted point (as reference or consumed source)
  bool fused = false;

  impl::ViewMaps Maps() const {
    return {ToIntrinsics(camera), depth.data(), normal.data(),
            color.empty() ? nullptr : color.data(), color.empty() ? 0 : color.channels()};
  }
};

// A point of one row before it goes to the world frame, and the source pixels it consumed.
struct RowOutput {
  std::vector<impl::FusedPixel> pixels;
  std::vector<std::pair<int, int>> consumed;  // (source slot, pixel index)
};

}  // namespace

struct StreamingFusion::Impl {
  FusionOptions options;
  impl::FusionParams params{};
  std::deque<WindowFrame> window;  // ascending ids
  int last_frame = -1;
  bool finished = false;
  FusionStats stats;

  void Admit(int frame, const Frame& data, DepthNormalMaps&& maps);
  FusedBatch Fuse(WindowFrame& ref);
  // Fuses the references that can gain no sources beyond `horizon` (the last frame that will ever
  // be pushed before them) and retires frames no pending reference needs.
  std::vector<FusedBatch> Advance(int horizon, bool all);
  void Retire(const WindowFrame& f);
};

StreamingFusion::StreamingFusion(const FusionOptions& options) : impl_(std::make_unique<Impl>()) {
  std::string error;
  if (!options.Check(&error)) throw std::invalid_argument("FusionOptions: " + error);
  impl_->options = options;
  impl_->params.min_views = options.min_views;
  impl_->params.max_reprojection = options.max_reprojection;
  impl_->params.max_relative_depth = options.max_relative_depth;
  impl_->params.min_normal_cos =
      static_cast<float>(std::cos(options.max_normal_angle_deg * kPi / 180.0));
}

StreamingFusion::~StreamingFusion() = default;

void StreamingFusion::Impl::Admit(int frame, const Frame& data, DepthNormalMaps&& maps) {
  WindowFrame f;
  f.id = frame;
  f.name = data.name;
  f.camera = data.camera;
  f.T_world_camera = data.T_world_camera;
  f.depth = std::move(maps.depth);
  f.normal = std::move(maps.normal);
  const float max_depth = options.max_depth > 0.f ? options.max_depth : INFINITY;
  const bool use_cost = !maps.cost.empty() && options.max_cost < 2.f;
  float* depth = f.depth.data();
  ParallelFor(
      0, f.depth.height(),
      [&](int y) {
        for (int x = 0; x < f.depth.width(); ++x) {
          float& d = depth[static_cast<size_t>(y) * f.depth.width() + x];
          if (d < options.min_depth || d > max_depth || data.Masked(x, y) ||
              (use_cost && !(maps.cost(x, y) <= options.max_cost))) {
            d = 0.f;
          }
        }
      },
      options.num_threads);
  f.color = data.image;
  f.used = ImageU8(f.depth.width(), f.depth.height(), 1, 0);
  window.push_back(std::move(f));
}

FusedBatch StreamingFusion::Impl::Fuse(WindowFrame& ref) {
  const Timer timer;
  FusedBatch batch;
  batch.frame = ref.id;
  ref.fused = true;
  // Sources: the other frames within the radius, nearest in time first (the order does not change
  // which pixels are consistent, only the order of the sums).
  std::vector<WindowFrame*> sources;
  for (WindowFrame& f : window) {
    if (f.id != ref.id && std::abs(f.id - ref.id) <= options.window_radius) sources.push_back(&f);
  }
  std::stable_sort(sources.begin(), sources.end(), [&](const WindowFrame* a, const WindowFrame* b) {
    return std::abs(a->id - ref.id) < std::abs(b->id - ref.id);
  });
  if (sources.size() > static_cast<size_t>(impl::kMaxSources)) sources.resize(impl::kMaxSources);
  if (static_cast<int>(sources.size()) < options.min_views) {
    stats.frames_fused++;
    stats.seconds += timer.Seconds();
    return batch;
  }
  std::vector<impl::SourceLink> links(sources.size());
  for (size_t i = 0; i < sources.size(); ++i) {
    links[i].maps = sources[i]->Maps();
    links[i].T_src_ref = ToRigid(sources[i]->T_world_camera.inverse() * ref.T_world_camera);
  }
  const impl::ViewMaps ref_maps = ref.Maps();
  const int width = ref.depth.width(), height = ref.depth.height();
  const int num_sources = static_cast<int>(links.size());
  std::vector<RowOutput> rows(height);
  ParallelFor(
      0, height,
      [&](int y) {
        RowOutput& row = rows[y];
        int source_pixel[impl::kMaxSources];
        uint8_t* used = ref.used.row(y);
        for (int x = 0; x < width; ++x) {
          if (used[x] != 0) continue;  // already emitted with an earlier reference
          impl::FusedPixel p;
          const int n =
              impl::FusePixel(ref_maps, links.data(), num_sources, params, x, y, &p, source_pixel);
          if (n < params.min_views) continue;
          used[x] = 1;
          row.pixels.push_back(p);
          for (int i = 0; i < num_sources; ++i) {
            if (source_pixel[i] >= 0) row.consumed.emplace_back(i, source_pixel[i]);
          }
        }
      },
      options.num_threads);

  // The rows' points in row order, into the world frame in parallel.
  std::vector<size_t> first(height + 1, 0);
  for (int y = 0; y < height; ++y) first[y + 1] = first[y] + rows[y].pixels.size();
  const size_t total = first[height];
  PointCloud& cloud = batch.cloud;
  cloud.points.resize(total);
  cloud.normals.resize(total);
  cloud.colors.resize(total);
  batch.num_views.resize(total);
  const Eigen::Matrix3d R = ref.T_world_camera.linear();
  const Eigen::Vector3d t = ref.T_world_camera.translation();
  ParallelFor(
      0, height,
      [&](int y) {
        size_t i = first[y];
        for (const impl::FusedPixel& p : rows[y].pixels) {
          const Eigen::Vector3d X = R * Eigen::Vector3d(p.point.x, p.point.y, p.point.z) + t;
          const Eigen::Vector3d n = R * Eigen::Vector3d(p.normal.x, p.normal.y, p.normal.z);
          cloud.points[i] = X.cast<float>();
          cloud.normals[i] = n.normalized().cast<float>();
          Color c(0, 0, 0);
          if (p.num_colors > 0) {
            for (int k = 0; k < 3; ++k) {
              c[k] = static_cast<uint8_t>(std::clamp(std::lround(p.color[k]), 0l, 255l));
            }
          }
          cloud.colors[i] = c;
          batch.num_views[i] = static_cast<uint8_t>(p.num_views);
          ++i;
        }
      },
      options.num_threads);
  // Serial: two references' pixels may consume the same source pixel.
  for (const RowOutput& row : rows) {
    for (const auto& [slot, index] : row.consumed) sources[slot]->used.data()[index] = 1;
  }
  stats.points += static_cast<int64_t>(total);
  stats.frames_fused++;
  stats.seconds += timer.Seconds();
  return batch;
}

void StreamingFusion::Impl::Retire(const WindowFrame& f) {
  const size_t n = f.depth.num_pixels();
  const float* d = f.depth.data();
  const uint8_t* u = f.used.data();
  for (size_t i = 0; i < n; ++i) {
    if (d[i] > 0.f) {
      stats.input_pixels++;
      stats.covered_pixels += u[i] != 0;
    }
  }
}

std::vector<FusedBatch> StreamingFusion::Impl::Advance(int horizon, bool all) {
  const int radius = options.window_radius;
  std::vector<FusedBatch> batches;
  for (WindowFrame& f : window) {
    if (!f.fused && (all || f.id + radius <= horizon)) batches.push_back(Fuse(f));
  }
  // The first reference still to come: an unfused frame of the window or a later push.
  int first_pending = all ? INT_MAX : horizon + 1;
  for (const WindowFrame& f : window) {
    if (!f.fused) first_pending = std::min(first_pending, f.id);
  }
  while (!window.empty() && window.front().fused &&
         (all || window.front().id < first_pending - radius)) {
    Retire(window.front());
    window.pop_front();
  }
  stats.frames_held = static_cast<int>(window.size());
  return batches;
}

std::vector<FusedBatch> StreamingFusion::Push(int frame, const Frame& data,
                                              DepthNormalMaps&& maps) {
  Impl& s = *impl_;
  if (s.finished) throw std::logic_error("StreamingFusion::Push after Finish");
  if (frame <= s.last_frame) {
    throw std::invalid_argument(
        StrCat("StreamingFusion::Push: frame ", frame, " does not follow frame ", s.last_frame));
  }
  s.last_frame = frame;
  s.stats.frames_pushed++;
  const std::string problem = internal::FindCorruption(data, maps);
  if (!problem.empty()) {
    const std::string source = StrCat("frame ", frame, " (", data.name, ")");
    if (!s.options.skip_corrupt_frames) throw InputError(source, problem);
    LogWarning(StrCat(source, ": ", problem, "; fusing without this frame"));
    s.stats.corrupt_frames++;
  } else if (!maps.depth.empty()) {
    s.Admit(frame, data, std::move(maps));
  }
  return s.Advance(frame, false);
}

std::vector<FusedBatch> StreamingFusion::Finish() {
  Impl& s = *impl_;
  if (s.finished) return {};
  s.finished = true;
  return s.Advance(s.last_frame, true);
}

int StreamingFusion::last_frame() const { return impl_->last_frame; }
const FusionStats& StreamingFusion::stats() const { return impl_->stats; }
const FusionOptions& StreamingFusion::options() const { return impl_->options; }

// ---------------------------------------------------------------------------------------------
// State: magic, version, the options (must match), counters, then the window's frames; an FNV-1a
// hash of everything before it closes the blob.
// ---------------------------------------------------------------------------------------------

namespace {

template <typename Writer>
void PutOptions(Writer& w, const FusionOptions& o) {
  w.template Put<float>(o.max_reprojection);
  w.template Put<float>(o.max_relative_depth);
  w.template Put<float>(o.max_normal_angle_deg);
  w.template Put<int32_t>(o.min_views);
  w.template Put<int32_t>(o.window_radius);
  w.template Put<float>(o.min_depth);
  w.template Put<float>(o.max_depth);
  w.template Put<float>(o.max_cost);
}

}  // namespace

std::string StreamingFusion::SaveState() const {
  const Impl& s = *impl_;
  internal::ByteWriter w;
  w.bytes().append(kStateMagic, sizeof(kStateMagic));
  w.Put<uint32_t>(kStateVersion);
  PutOptions(w, s.options);
  w.Put<int32_t>(s.last_frame);
  w.Put<uint8_t>(s.finished ? 1 : 0);
  w.Put<int32_t>(s.stats.frames_pushed);
  w.Put<int32_t>(s.stats.frames_fused);
  w.Put<int32_t>(s.stats.corrupt_frames);
  w.Put<int64_t>(s.stats.input_pixels);
  w.Put<int64_t>(s.stats.covered_pixels);
  w.Put<int64_t>(s.stats.points);
  w.Put<double>(s.stats.seconds);
  w.Put<uint64_t>(s.window.size());
  for (const WindowFrame& f : s.window) {
    w.Put<int32_t>(f.id);
    w.PutString(f.name);
    w.Put<int32_t>(f.camera.width);
    w.Put<int32_t>(f.camera.height);
    for (double v : {f.camera.fx, f.camera.fy, f.camera.cx, f.camera.cy}) w.Put<double>(v);
    w.PutArray(f.T_world_camera.matrix().data(), 16);
    w.Put<uint8_t>(f.fused ? 1 : 0);
    w.Put<int32_t>(f.color.empty() ? 0 : f.color.channels());
    w.PutArray(f.depth.data(), f.depth.size());
    w.PutArray(f.normal.data(), f.normal.size());
    w.PutArray(f.color.data(), f.color.size());
    w.PutArray(f.used.data(), f.used.size());
  }
  const uint64_t hash = internal::Fnv1a64(w.bytes().data(), w.bytes().size());
  w.Put<uint64_t>(hash);
  return std::move(w.bytes());
}

void StreamingFusion::RestoreState(const std::string& state) {
  if (state.size() < sizeof(kStateMagic) + sizeof(uint64_t) ||
      state.compare(0, sizeof(kStateMagic), kStateMagic, sizeof(kStateMagic)) != 0) {
    throw InputError(kStateSource, "not a fusion state (bad magic)");
  }
  uint64_t stored_hash = 0;
  std::memcpy(&stored_hash, state.data() + state.size() - sizeof(uint64_t), sizeof(uint64_t));
  if (internal::Fnv1a64(state.data(), state.size() - sizeof(uint64_t)) != stored_hash) {
    throw InputError(kStateSource, "corrupt (checksum mismatch)");
  }
  internal::ByteReader r(state.data(), state.size() - sizeof(uint64_t), kStateSource);
  for (size_t i = 0; i < sizeof(kStateMagic); ++i) r.Get<char>();
  if (const uint32_t version = r.Get<uint32_t>(); version != kStateVersion) {
    throw InputError(kStateSource, StrCat("version ", version, " is not supported (expected ",
                                          kStateVersion, ")"));
  }
  internal::ByteWriter expected_options;
  PutOptions(expected_options, impl_->options);
  std::string stored_options(expected_options.bytes().size(), '\0');
  for (char& c : stored_options) c = r.Get<char>();
  if (stored_options != expected_options.bytes()) {
    throw InputError(kStateSource, "was saved with other fusion options than these");
  }
  Impl s;
  s.options = impl_->options;
  s.params = impl_->params;
  s.last_frame = r.Get<int32_t>();
  s.finished = r.Get<uint8_t>() != 0;
  s.stats.frames_pushed = r.Get<int32_t>();
  s.stats.frames_fused = r.Get<int32_t>();
  s.stats.corrupt_frames = r.Get<int32_t>();
  s.stats.input_pixels = r.Get<int64_t>();
  s.stats.covered_pixels = r.Get<int64_t>();
  s.stats.points = r.Get<int64_t>();
  s.stats.seconds = r.Get<double>();
  const uint64_t num_frames = r.Get<uint64_t>();
  if (num_frames > static_cast<uint64_t>(4 * s.options.window_radius + 2)) {
    throw InputError(kStateSource, StrCat("corrupt: ", num_frames, " frames in the window"));
  }
  for (uint64_t k = 0; k < num_frames; ++k) {
    WindowFrame f;
    f.id = r.Get<int32_t>();
    f.name = r.GetString(4096);
    f.camera.width = r.Get<int32_t>();
    f.camera.height = r.Get<int32_t>();
    f.camera.fx = r.Get<double>();
    f.camera.fy = r.Get<double>();
    f.camera.cx = r.Get<double>();
    f.camera.cy = r.Get<double>();
    std::string error;
    if (!f.camera.Check(&error) ||
        static_cast<uint64_t>(f.camera.width) * f.camera.height > r.remaining()) {
      throw InputError(kStateSource, "corrupt: a frame's camera is invalid");
    }
    r.GetArray(f.T_world_camera.matrix().data(), 16);
    f.fused = r.Get<uint8_t>() != 0;
    const int channels = r.Get<int32_t>();
    if (channels != 0 && channels != 1 && channels != 3) {
      throw InputError(kStateSource,
                       "corrupt: a frame's colour has " + std::to_string(channels) + " channels");
    }
    const int w = f.camera.width, h = f.camera.height;
    f.depth = ImageF(w, h, 1);
    f.normal = ImageF(w, h, 3);
    if (channels > 0) f.color = ImageU8(w, h, channels);
    f.used = ImageU8(w, h, 1);
    r.GetArray(f.depth.data(), f.depth.size());
    r.GetArray(f.normal.data(), f.normal.size());
    r.GetArray(f.color.data(), f.color.size());
    r.GetArray(f.used.data(), f.used.size());
    if (!s.window.empty() && f.id <= s.window.back().id) {
      throw InputError(kStateSource, "corrupt: frames are not in order");
    }
    s.window.push_back(std::move(f));
  }
  if (r.remaining() != 0) throw InputError(kStateSource, "corrupt: trailing bytes");
  impl_->window = std::move(s.window);
  impl_->last_frame = s.last_frame;
  impl_->finished = s.finished;
  impl_->stats = s.stats;
  impl_->stats.frames_held = static_cast<int>(impl_->window.size());
}

}  // namespace urbanmvs::fusion
