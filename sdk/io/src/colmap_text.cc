// COLMAP's text model. Numbers are written with 17 significant digits (as COLMAP does), which
// reproduces every double exactly on reading.
#include <cstdio>
#include <limits>

#include "colmap_internal.h"
#include "file_util.h"
#include "urbanmvs/core/error.h"
#include "urbanmvs/core/log.h"
#include "urbanmvs/io/colmap_model.h"

namespace urbanmvs::io {

namespace {

using internal::JoinPath;

// Data lines (not comments, not blank) with their 1-based numbers. images.txt's keypoint lines may
// be blank, so with `paired` the line after each data line is kept whatever it holds.
struct TextLine {
  std::vector<std::string> words;
  int number = 0;
};

std::vector<TextLine> DataLines(const std::string& path, bool paired) {
  const std::vector<std::string> lines = internal::SplitLines(internal::ReadFileBytes(path));
  std::vector<TextLine> out;
  for (size_t i = 0; i < lines.size(); ++i) {
    std::vector<std::string> words = internal::SplitWords(lines[i]);
    if (words.empty() || words[0][0] == '#') continue;
    out.push_back({std::move(words), static_cast<int>(i) + 1});
    if (paired) {
      ++i;
      if (i >= lines.size()) {
        throw InputError(path, StrCat("line ", out.back().number,
                                      ": image without its keypoint line (file truncated?)"));
      }
      out.push_back({internal::SplitWords(lines[i]), static_cast<int>(i) + 1});
    }
  }
  return out;
}

template <typename T>
T ParseId(const std::string& token, const std::string& path, int line, const char* what) {
  uint64_t v = 0;
  if (!internal::ParseUint64(token, &v) || v > std::numeric_limits<T>::max()) {
    throw InputError(path, StrCat("line ", line, ": ", what, " '", token, "' is not a valid id"));
  }
  return static_cast<T>(v);
}

double ParseNumber(const std::string& token, const std::string& path, int line) {
  double v = 0;
  if (!internal::ParseDouble(token, &v)) {
    throw InputError(path, StrCat("line ", line, ": '", token, "' is not a finite number"));
  }
  return v;
}

std::string Format(double v) {
  char buffer[40];
  std::snprintf(buffer, sizeof(buffer), "%.17g", v);
  return buffer;
}

void ReadCameras(const std::string& path, ColmapModel* model) {
  for (const TextLine& line : DataLines(path, false)) {
    const auto& w = line.words;
    if (w.size() < 4) {
      throw InputError(path, StrCat("line ", line.number,
                                    ": expected CAMERA_ID MODEL WIDTH HEIGHT PARAMS[], found ",
                                    w.size(), " values"));
    }
    ColmapCamera c;
    c.camera_id = ParseId<uint32_t>(w[0], path, line.number, "camera id");
    c.model = w[1];
    const int num_params = ColmapNumParams(c.model);
    if (num_params < 0) {
      throw InputError(path,
                       StrCat("line ", line.number, ": unknown camera model '", c.model, "'"));
    }
    c.width = ParseId<uint64_t>(w[2], path, line.number, "width");
    c.height = ParseId<uint64_t>(w[3], path, line.number, "height");
    // The binary reader's bound: sizes become ints (PinholeFromColmap), 2^32 + 160 must not be 160.
    if (c.width == 0 || c.height == 0 || c.width > (1u << 20) || c.height > (1u << 20)) {
      throw InputError(path, StrCat("line ", line.number, ": image size ", c.width, "x", c.height));
    }
    if (static_cast<int>(w.size()) != 4 + num_params) {
      throw InputError(path, StrCat("line ", line.number, ": ", c.model, " needs ", num_params,
                                    " parameters, found ", w.size() - 4));
    }
    for (size_t i = 4; i < w.size(); ++i) c.params.push_back(ParseNumber(w[i], path, line.number));
    if (!model->cameras.emplace(c.camera_id, c).second) {
      throw InputError(path,
                       StrCat("line ", line.number, ": camera ", c.camera_id, " appears twice"));
    }
  }
}

void ReadImages(const std::string& path, ColmapModel* model) {
  const std::vector<TextLine> lines = DataLines(path, true);
  for (size_t i = 0; i + 1 < lines.size(); i += 2) {
    const TextLine& head = lines[i];
    const auto& w = head.words;
    if (w.size() != 10) {
      throw InputError(
          path, StrCat("line ", head.number,
                       ": expected IMAGE_ID QW QX QY QZ TX TY TZ CAMERA_ID NAME, found ", w.size(),
                       " values"));
    }
    ColmapImage image;
    image.image_id = ParseId<uint32_t>(w[0], path, head.number, "image id");
    for (int k = 0; k < 4; ++k) image.qvec[k] = ParseNumber(w[1 + k], path, head.number);
    for (int k = 0; k < 3; ++k) image.tvec[k] = ParseNumber(w[5 + k], path, head.number);
    if (image.qvec.norm() < 1e-6) {
      throw InputError(path, StrCat("line ", head.number, ": quaternion of zero length"));
    }
    image.camera_id = ParseId<uint32_t>(w[8], path, head.number, "camera id");
    image.name = w[9];
    const TextLine& points = lines[i + 1];
    if (points.words.size() % 3 != 0) {
      throw InputError(path,
                       StrCat("line ", points.number, ": keypoints come as X Y POINT3D_ID, found ",
                              points.words.size(), " values"));
    }
    const size_t n = points.words.size() / 3;
    image.points2d.resize(n);
    image.point3d_ids.resize(n);
    for (size_t k = 0; k < n; ++k) {
      image.points2d[k] =
          Eigen::Vector2d(ParseNumber(points.words[3 * k], path, points.number),
                          ParseNumber(points.words[3 * k + 1], path, points.number));
      int64_t id = 0;
      if (!internal::ParseInt64(points.words[3 * k + 2], &id) || id < -1) {
        throw InputError(path, StrCat("line ", points.number, ": '", points.words[3 * k + 2],
                                      "' is not a 3D point id (or -1)"));
      }
      image.point3d_ids[k] = id;
    }
    if (!model->images.emplace(image.image_id, std::move(image)).second) {
      throw InputError(path, StrCat("line ", head.number, ": image ", w[0], " appears twice"));
    }
  }
}

void ReadPoints(const std::string& path, ColmapModel* model) {
  for (const TextLine& line : DataLines(path, false)) {
    const auto& w = line.words;
    if (w.size() < 8 || (w.size() - 8) % 2 != 0) {
      throw InputError(path,
                       StrCat("line ", line.number,
                              ": expected POINT3D_ID X Y Z R G B ERROR (IMAGE_ID POINT2D_IDX)*, "
                              "found ",
                              w.size(), " values"));
    }
    ColmapPoint3D p;
    p.point3d_id = ParseId<uint64_t>(w[0], path, line.number, "point id");
    for (int k = 0; k < 3; ++k) p.xyz[k] = ParseNumber(w[1 + k], path, line.number);
    for (int k = 0; k < 3; ++k) {
      uint64_t c = 0;
      if (!internal::ParseUint64(w[4 + k], &c) || c > 255) {
        throw InputError(
            path, StrCat("line ", line.number, ": colour '", w[4 + k], "' is not in 0..255"));
      }
      p.color[k] = static_cast<uint8_t>(c);
    }
    p.error = ParseNumber(w[7], path, line.number);
    for (size_t k = 8; k < w.size(); k += 2) {
      ColmapTrackElement e;
      e.image_id = ParseId<uint32_t>(w[k], path, line.number, "image id");
      e.point2d_idx = ParseId<uint32_t>(w[k + 1], path, line.number, "keypoint index");
      p.track.push_back(e);
    }
    if (!model->points3d.emplace(p.point3d_id, std::move(p)).second) {
      throw InputError(path, StrCat("line ", line.number, ": point ", w[0], " appears twice"));
    }
  }
}

}  // namespace

ColmapModel ReadColmapModelText(const std::string& dir) {
  ColmapModel model;
  const std::string images_path = JoinPath(dir, "images.txt");
  const std::string points_path = JoinPath(dir, "points3D.txt");
  ReadCameras(JoinPath(dir, "cameras.txt"), &model);
  ReadImages(images_path, &model);
  ReadPoints(points_path, &model);
  internal::CheckColmapReferences(model, images_path, points_path);
  return model;
}

void WriteColmapModelText(const std::string& dir, const ColmapModel& model) {
  internal::CheckColmapWritable(model, JoinPath(dir, "images.txt"));
  std::string text =
      "# Camera list with one line of data per camera:\n"
      "#   CAMERA_ID, MODEL, WIDTH, HEIGHT, PARAMS[]\n"
      "# Number of cameras: " +
      std::to_string(model.cameras.size()) + "\n";
  for (const auto& [id, c] : model.cameras) {
    text += StrCat(id, " ", c.model, " ", c.width, " ", c.height);
    for (double p : c.params) text += " " + Format(p);
    text += "\n";
  }
  internal::WriteFileAtomically(JoinPath(dir, "cameras.txt"), text);

  size_t observations = 0;
  for (const auto& [id, image] : model.images) observations += image.NumObserved();
  text =
      "# Image list with two lines of data per image:\n"
      "#   IMAGE_ID, QW, QX, QY, QZ, TX, TY, TZ, CAMERA_ID, NAME\n"
      "#   POINTS2D[] as (X, Y, POINT3D_ID)\n"
      "# Number of images: " +
      std::to_string(model.images.size()) + ", mean observations per image: " +
      Format(model.images.empty() ? 0.0 : double(observations) / model.images.size()) + "\n";
  for (const auto& [id, image] : model.images) {
    text += std::to_string(id);
    for (int k = 0; k < 4; ++k) text += " " + Format(image.qvec[k]);
    for (int k = 0; k < 3; ++k) text += " " + Format(image.tvec[k]);
    text += StrCat(" ", image.camera_id, " ", image.name, "\n");
    for (size_t k = 0; k < image.points2d.size(); ++k) {
      if (k > 0) text += ' ';
      text += Format(image.points2d[k].x()) + " " + Format(image.points2d[k].y()) + " " +
              std::to_string(image.point3d_ids[k]);
    }
    text += "\n";
  }
  internal::WriteFileAtomically(JoinPath(dir, "images.txt"), text);

  size_t track_length = 0;
  for (const auto& [id, p] : model.points3d) track_length += p.track.size();
  text =
      "# 3D point list with one line of data per point:\n"
      "#   POINT3D_ID, X, Y, Z, R, G, B, ERROR, TRACK[] as (IMAGE_ID, POINT2D_IDX)\n"
      "# Number of points: " +
      std::to_string(model.points3d.size()) + ", mean track length: " +
      Format(model.points3d.empty() ? 0.0 : double(track_length) / model.points3d.size()) + "\n";
  for (const auto& [id, p] : model.points3d) {
    text += std::to_string(id);
    for (int k = 0; k < 3; ++k) text += " " + Format(p.xyz[k]);
    text += StrCat(" ", int(p.color[0]), " ", int(p.color[1]), " ", int(p.color[2]), " ",
                   Format(p.error));
    for (const ColmapTrackElement& e : p.track) text += StrCat(" ", e.image_id, " ", e.point2d_idx);
    text += "\n";
  }
  internal::WriteFileAtomically(JoinPath(dir, "points3D.txt"), text);
}

}  // namespace urbanmvs::io
