// A dataset read on demand: cameras, poses and timestamps are read once, as io::ReadDataset reads
// them without images or scans; each image, its mask and its stereo
// partner are read when a stage loads the frame. A drive of any length then needs the memory of the
// frames in use, not of the whole recording.
//
//   io::DatasetFrameSource frames("kitti/dataset/sequences/04", options);
//   patch_match.Run(frames, on_result);  // images read as frames enter PatchMatch's window
#pragma once

#include <string>

#include "urbanmvs/core/sequence.h"
#include "urbanmvs/io/dataset.h"

namespace urbanmvs::io {

class DatasetFrameSource : public FrameSource {
 public:
  // Reads the frames' cameras and poses (options.load_images and load_scans are ignored: a frame
  // source gives images). Throws what ReadDataset throws (InputError naming the file), and
  // InputError(path, ...) when the range holds no frame.
  DatasetFrameSource(std::string path, const DatasetOptions& options);

  // Every frame (and stereo partner, with options.load_right) without its image.
  const Sequence& info() const { return info_; }

  int size() const override { return info_.size(); }
  Frame Info(int i) const override { return info_.frames.at(i); }
  // Reads the image (grey with options.grey) and the mask (options.mask_dir). Throws InputError
  // naming the file when it is missing, unreadable or of another size than the frame's camera.
  // Thread-safe.
  Frame Load(int i) const override;
  bool HasRight() const override { return info_.HasRight(); }
  Frame RightInfo(int i) const override { return info_.right_frames.at(i); }
  Frame LoadRight(int i) const override;
  std::string Source() const override { return path_; }

 private:
  Frame LoadFrom(const Frame& info, const std::string& image_dir, bool with_mask) const;

  std::string path_;
  DatasetOptions options_;
  std::string image_dir_, right_dir_;
  Sequence info_;
};

}  // namespace urbanmvs::io
