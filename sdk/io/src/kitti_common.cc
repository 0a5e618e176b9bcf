#include "kitti_common.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <limits>

#include "file_util.h"
#include "urbanmvs/core/error.h"
#include "urbanmvs/core/log.h"
#include "urbanmvs/io/image_io.h"

namespace urbanmvs::io::internal {

namespace fs = std::filesystem;

CalibFile::CalibFile(const std::string& path) : path_(path) {
  const std::vector<std::string> lines = SplitLines(ReadFileBytes(path));
  for (size_t i = 0; i < lines.size(); ++i) {
    const std::vector<std::string> words = SplitWords(lines[i]);
    if (words.empty()) continue;
    const std::string& first = words[0];
    const int line = static_cast<int>(i) + 1;
    if (first.size() < 2 || first.back() != ':') {
      throw InputError(path,
                       StrCat("line ", line, ": expected 'KEY: values', found '", lines[i], "'"));
    }
    const std::string key = first.substr(0, first.size() - 1);
    if (entries_.count(key)) {
      throw InputError(path, StrCat("line ", line, ": ", key, " appears twice (first on line ",
                                    entries_[key].line, ")"));
    }
    entries_[key] = {std::vector<std::string>(words.begin() + 1, words.end()), line};
  }
}

std::vector<double> CalibFile::Numbers(const std::string& key, size_t count) const {
  const auto it = entries_.find(key);
  if (it == entries_.end()) throw InputError(path_, "missing " + key);
  const CalibEntry& e = it->second;
  const std::string where = StrCat("line ", e.line, " (", key, ")");
  if (e.tokens.size() != count) {
    throw InputError(path_,
                     StrCat(where, ": expected ", count, " numbers, found ", e.tokens.size()));
  }
  return ParseDoubles(e.tokens, path_, where);
}

std::vector<NumberedFile> ListNumberedFiles(const std::string& dir,
                                            const std::vector<std::string>& extensions) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw InputError(dir, "missing folder");
  std::vector<NumberedFile> files;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const fs::path& p = entry.path();
    const std::string stem = p.stem().string();
    if (stem.empty() || stem.size() > 10 ||
        !std::all_of(stem.begin(), stem.end(), [](char c) { return c >= '0' && c <= '9'; })) {
      continue;
    }
    // Extensions in any case (".PNG" as ".png").
    std::string extension = p.extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (std::find(extensions.begin(), extensions.end(), extension) == extensions.end()) {
      continue;
    }
    const long long number = std::stoll(stem);
    if (number > std::numeric_limits<int>::max()) continue;
    files.push_back({static_cast<int>(number), p.filename().string()});
  }
  if (ec) throw InputError(dir, "cannot list the folder: " + ec.message());
  std::sort(files.begin(), files.end(),
            [](const NumberedFile& a, const NumberedFile& b) { return a.number < b.number; });
  for (size_t i = 1; i < files.size(); ++i) {
    if (files[i].number == files[i - 1].number) {
      throw InputError(dir, "two files for frame " + std::to_string(files[i].number) + ": " +
                                files[i - 1].name + " and " + files[i].name);
    }
  }
  if (files.empty()) {
    std::string ext;
    for (const auto& e : extensions) ext += (ext.empty() ? "" : "/") + e;
    throw InputError(dir, "no numbered " + ext + " files");
  }
  return files;
}

std::vector<NumberedFile> SelectRange(const std::vector<NumberedFile>& files, int first, int last,
                                      int step, const std::string& dir) {
  std::vector<NumberedFile> selected;
  int position = 0;
  for (const NumberedFile& f : files) {
    if (f.number < first || (last >= 0 && f.number > last)) continue;
    if (position++ % step == 0) selected.push_back(f);
  }
  if (selected.empty()) {
    throw InputError(dir, StrCat("no frames in range ", first, ":",
                                 last < 0 ? "" : std::to_string(last), " (the folder holds frames ",
                                 files.front().number, " to ", files.back().number, ")"));
  }
  return selected;
}

void CheckSameImageSize(const std::vector<Frame>& frames, const std::string& image_dir) {
  if (frames.empty()) return;
  const PinholeCamera& first = frames[0].camera;
  for (const Frame& f : frames) {
    if (f.camera.width == first.width && f.camera.height == first.height) continue;
    throw InputError(JoinPath(image_dir, f.name),
                     StrCat("is ", f.camera.width, "x", f.camera.height, ", but ", frames[0].name,
                            " of the same camera is ", first.width, "x", first.height,
                            " (one calibration serves every image)"));
  }
}

void LoadImageInto(const std::string& path, bool load_image, bool grey, Frame* frame, int* width,
                   int* height) {
  if (load_image) {
    frame->image = ReadImage(path);
    if (grey) frame->image = ToGrey(frame->image);
    *width = frame->image.width();
    *height = frame->image.height();
  } else {
    const ImageInfo info = ReadImageInfo(path);
    *width = info.width;
    *height = info.height;
  }
}

ImageU8 LoadMaskFor(const std::string& mask_dir, const std::string& name, int width, int height) {
  const std::string colmap_name = JoinPath(mask_dir, name + ".png");
  std::error_code ec;
  if (fs::exists(colmap_name, ec)) return ReadMask(colmap_name, width, height);
  const std::string same_name = JoinPath(mask_dir, name);
  if (fs::exists(same_name, ec)) return ReadMask(same_name, width, height);
  throw InputError(colmap_name, "missing mask of image " + name + " (nor " + same_name + ")");
}

double OrthonormalityError(const Eigen::Matrix3d& r) {
  return (r * r.transpose() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
}

}  // namespace urbanmvs::io::internal
