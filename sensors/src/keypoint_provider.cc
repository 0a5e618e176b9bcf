#include "urbanmvs/sensors/keypoint_provider.h"

#include <cmath>
#include <map>
#include <stdexcept>

#include "provider_factories.h"
#include "urbanmvs/core/error.h"
#include "urbanmvs/core/log.h"
#include "urbanmvs/core/options.h"
#include "urbanmvs/sensors/densify.h"

namespace urbanmvs::sensors {

const char* ToString(KeypointAlignmentMode mode) {
  switch (mode) {
    case KeypointAlignmentMode::kAuto:
      return "auto";
    case KeypointAlignmentMode::kExplicit:
      return "explicit";
    case KeypointAlignmentMode::kColmapImages:
      return "colmap_images";
  }
  return "unknown";
}

bool FromString(const std::string& text, KeypointAlignmentMode* mode) {
  for (KeypointAlignmentMode m : {KeypointAlignmentMode::kAuto, KeypointAlignmentMode::kExplicit,
                                  KeypointAlignmentMode::kColmapImages}) {
    if (text == ToString(m)) {
      *mode = m;
      return true;
    }
  }
  return false;
}

Pose KeypointSeedOptions::ExplicitTransform() const {
  constexpr double kDegToRad = 3.14159265358979323846 / 180.0;
  const Eigen::Vector3d r(rotation_x_deg * kDegToRad, rotation_y_deg * kDegToRad,
                          rotation_z_deg * kDegToRad);
  Pose T = Pose::Identity();
  if (r.norm() > 0) T.linear() = Eigen::AngleAxisd(r.norm(), r.normalized()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(translation_x, translation_y, translation_z);
  return T;
}

bool KeypointSeedOptions::Check(std::string* error) const {
  URBANMVS_CHECK_OPTION_GE(min_observations, 1);
  URBANMVS_CHECK_OPTION_GE(max_error, 0.0);
  for (double x : {translation_x, translation_y, translation_z, rotation_x_deg, rotation_y_deg,
                   rotation_z_deg}) {
    if (!std::isfinite(x)) {
      if (error != nullptr) *error = "translation_*/rotation_*_deg: must be finite";
      return false;
    }
  }
  URBANMVS_CHECK_OPTION_GE(source_width, 0);
  if (!projection.Check(error)) return false;
  if (!quality.Check(error)) {
    if (error != nullptr) *error = "quality." + *error;
    return false;
  }
  return true;
}

namespace {

class KeypointSeedProvider : public SeedProvider {
 public:
  // A world-keypoint source (read or in memory).
  KeypointSeedProvider(std::string name, WorldKeypoints keypoints,
                       const KeypointSeedOptions& options)
      : SeedProvider(options.quality),
        name_(std::move(name)),
        options_(options),
        keypoints_(std::move(keypoints)),
        per_image_(false) {}
  // Per-image files, read in Prepare().
  KeypointSeedProvider(std::string name, const KeypointSeedOptions& options)
      : SeedProvider(options.quality),
        name_(std::move(name)),
        options_(options),
        per_image_(true) {}

  std::string name() const override { return name_; }

  void Prepare(const Sequence& sequence) override {
    if (per_image_) {
      per_image_samples_.clear();
      for (const Frame& f : sequence.frames) {
        const double scale = options_.source_width > 0
                                 ? static_cast<double>(f.camera.width) / options_.source_width
                                 : 1.0;
        SparseDepth samples = ReadImageKeypoints(ImageKeypointPath(options_.path, f.name), scale);
        SparseDepth visible;
        for (const DepthSample& s : samples) {
          if (f.camera.InImage(s.u, s.v) && s.depth > options_.projection.min_depth &&
              s.depth <= options_.projection.max_depth) {
            visible.push_back(s);
          }
        }
        if (options_.projection.normals == KeypointNormals::kLocalFit) {
          FitNormals(f.camera, options_.projection, &visible);
        }
        per_image_samples_[f.name] = std::move(visible);
      }
    } else {
      T_world_model_ = Alignment(sequence);
      if (options_.projection.observed_only && !keypoints_.has_tracks) {
        LogWarning(StrCat(keypoints_.source,
                          ": no tracks; observed_only is ignored and every keypoint in "
                          "front of a camera seeds it"));
      }
    }
    prepared_ = true;
  }

  SparseDepth Samples(const Sequence& sequence, int frame) const override {
    if (!prepared_) throw std::logic_error("keypoint seed provider: Prepare() was not called");
    const Frame& f = sequence.frames[frame];
    if (per_image_) {
      const auto it = per_image_samples_.find(f.name);
      if (it == per_image_samples_.end()) {
        throw std::logic_error("keypoint seed provider: frame " + f.name + " was not prepared");
      }
      return it->second;
    }
    return ProjectKeypoints(keypoints_, T_world_model_, f, options_.projection);
  }

  SeedMap Rasterize(const SparseDepth& samples, const Frame& frame) const override {
    return DensifySamples(samples, frame.camera, options_.projection.window);
  }

 private:
  Pose Alignment(const Sequence& sequence) const {
    KeypointAlignmentMode mode = options_.alignment;
    if (mode == KeypointAlignmentMode::kAuto) {
      bool matches = false;
      for (const Frame& f : sequence.frames) matches |= keypoints_.image_poses.count(f.name) > 0;
      mode = matches ? KeypointAlignmentMode::kColmapImages : KeypointAlignmentMode::kExplicit;
    }
    if (mode == KeypointAlignmentMode::kExplicit) return options_.ExplicitTransform();
    const KeypointAlignment a = AlignToSequence(keypoints_, sequence);
    LogInfo(StrCat(keypoints_.source, ": aligned with ", a.num_matched,
                   " frames by image name (worst image ", a.max_translation_error, " m, ",
                   a.max_rotation_error_deg, " deg off)"));
    if (a.max_translation_error > 0.05 || a.max_rotation_error_deg > 0.5) {
      LogWarning(StrCat(keypoints_.source,
                        ": the model's image poses disagree with the sequence's by up to ",
                        a.max_translation_error, " m / ", a.max_rotation_error_deg,
                        " deg: were they made with other poses?"));
    }
    return a.T_world_model;
  }

  std::string name_;
  KeypointSeedOptions options_;
  WorldKeypoints keypoints_;
  bool per_image_;
  bool prepared_ = false;
  Pose T_world_model_ = Pose::Identity();
  std::map<std::string, SparseDepth> per_image_samples_;
};

void CheckOptions(const KeypointSeedOptions& options, const char* what) {
  if (std::string error; !options.Check(&error)) {
    throw std::invalid_argument(std::string(what) + ": " + error);
  }
}

}  // namespace

std::unique_ptr<SeedProvider> MakeKeypointSeedProvider(const KeypointSeedOptions& options) {
  CheckOptions(options, "KeypointSeedOptions");
  if (options.path.empty()) {
    throw std::invalid_argument("KeypointSeedOptions: path: a keypoint file or folder is required");
  }
  KeypointFormat format = options.format;
  if (format == KeypointFormat::kAuto) format = DetectKeypointFormat(options.path);
  if (format == KeypointFormat::kPerImage) {
    return std::make_unique<KeypointSeedProvider>("keypoints", options);
  }
  return std::make_unique<KeypointSeedProvider>(
      "keypoints",
      ReadWorldKeypoints(options.path, format, options.min_observations, options.max_error),
      options);
}

std::unique_ptr<SeedProvider> MakeKeypointSeedProvider(WorldKeypoints keypoints,
                                                       const KeypointSeedOptions& options,
                                                       const std::string& name) {
  CheckOptions(options, "KeypointSeedOptions");
  return std::make_unique<KeypointSeedProvider>(name, std::move(keypoints), options);
}

std::unique_ptr<SeedProvider> CreateKeypointSeedProvider(const io::Config& config,
                                                         const std::string& section) {
  KeypointSeedOptions options;
  config.Read(section, &options);
  return MakeKeypointSeedProvider(options);
}

}  // namespace urbanmvs::sensors
