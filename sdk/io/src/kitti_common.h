// Internal: pieces shared by the KITTI odometry and raw readers.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "urbanmvs/core/frame.h"

namespace urbanmvs::io::internal {

// A "key: v1 v2 ..." calibration file (KITTI calib.txt, calib_cam_to_cam.txt, ...).
struct CalibEntry {
  std::vector<std::string> tokens;
  int line = 0;  // 1-based
};
class CalibFile {
 public:
  // Throws InputError if the file cannot be read, a line has no "key:" or a key appears twice.
  explicit CalibFile(const std::string& path);
  bool Has(const std::string& key) const { return entries_.count(key) != 0; }
  // Exactly `count` finite numbers under `key`; throws InputError naming the key and line
  // otherwise.
  std::vector<double> Numbers(const std::string& key, size_t count) const;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::map<std::string, CalibEntry> entries_;
};

// A file of a numbered sequence: "000042.png" -> number 42.
struct NumberedFile {
  int number = 0;
  std::string name;
};
// The files in `dir` whose stem is all digits and whose extension is one of `extensions` (".png"),
// sorted by number. Throws InputError(dir, ...) if `dir` is not a folder or holds none.
std::vector<NumberedFile> ListNumberedFiles(const std::string& dir,
                                            const std::vector<std::string>& extensions);

// The files within [first, last] (last = -1: to the end), every step-th. Throws InputError(dir,
// ...) if the range selects nothing.
std::vector<NumberedFile> SelectRange(const std::vector<NumberedFile>& files, int first, int last,
                                      int step, const std::string& dir);

// Fills frame->image (grey if asked) or, when !load_image, only checks the header; returns the
// image size.
void LoadImageInto(const std::string& path, bool load_image, bool grey, Frame* frame, int* width,
                   int* height);

// Every frame's image has the size of the first one (one camera, one calibration; its size comes
// from the images): else InputError naming the image (image_dir/<frame name>) and both sizes.
void CheckSameImageSize(const std::vector<Frame>& frames, const std::string& image_dir);

// The mask of image `name` in mask_dir: <name>.png (COLMAP's naming) if present, else <name>.
// Throws InputError if neither exists or the size differs.
ImageU8 LoadMaskFor(const std::string& mask_dir, const std::string& name, int width, int height);

// Max |R R^T - I| of a 3x3 block, for "not a rotation" messages.
double OrthonormalityError(const Eigen::Matrix3d& r);

}  // namespace urbanmvs::io::internal
