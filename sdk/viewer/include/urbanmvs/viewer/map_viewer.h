// The map viewer (`urbanmvs view MAP`): a local, read-only web server over one folder that shows
// what the SDK wrote there in a browser: the tiles of a map (urbanmvs reconstruct, also an
// interrupted one: what its last checkpoint holds) as a point cloud with level of detail, the
// trajectory of the frames it was made from with each frame's image, depth preview and cost map
// (whatever the folder has: `urbanmvs depth DATASET --out MAP` adds them), and the plot and table
// of a seed-study folder.
//
//   viewer::MapViewer viewer("street_map", viewer::ViewerOptions{}, frames);
//   std::cout << viewer.Bind() << "\n";  // http://127.0.0.1:8080/
//   viewer.Serve();                       // until viewer.Stop() (from any thread)
//
// clang-format off
// What it serves (GET and HEAD only; every other method is refused with 405):
//   /                          the page (web/, embedded in the library at build time)
//   /three/...                 three.js's module build and OrbitControls, from ViewerOptions::three_js_dir
//   /api/index                 JSON: the folder's tiles (bounds, voxels, points), frames (poses in
//                              the map frame, intrinsics, which previews exist), seed study, files
//   /api/tile/X/Y?voxel=V      tile (X, Y) voxel-subsampled to V metres (>= the map's voxel size),
//                              as the binary layout of lod.h
//   /api/frame/I/image.png     frame I's image (from the FrameSource), depth.png (the folder's
//   /api/frame/I/depth.png     preview/NAME.png, else its depth map colourized), cost.png (its
//   /api/frame/I/cost.png      cost/NAME.cost.bin colourized)
//   /files/PATH                a regular file under the folder; PATH must be relative, without
//                              "..", and stay inside the folder once symbolic links are resolved
//                              (403 otherwise, 404 for what does not exist; no directory listings)
// clang-format on
// Bound to the loopback address, it also refuses requests whose Host header names another host (a
// web page elsewhere cannot reach it through DNS rebinding).
#pragma once

#include <memory>
#include <string>

#include "urbanmvs/core/sequence.h"

namespace urbanmvs::viewer {

struct ViewerOptions {
  // Address to listen on. The loopback default keeps the folder on this machine; any other address
  // (e.g. 0.0.0.0) shows the folder's files to every machine that can reach this one.
  std::string host = "127.0.0.1";
  // TCP port, [0, 65535]; 0 = a free port the system picks (Bind() returns the URL with it).
  int port = 8080;
  // three.js (Debian's libjs-three, r111): build/three.module.js and
  // examples/jsm/controls/OrbitControls.js are served from here. "" = the configured default.
  std::string three_js_dir;

  // Returns false and names the field in *error when an option is out of range.
  bool Check(std::string* error) const;
};

class MapViewer {
 public:
  // Reads what `folder` holds: a map (manifest.txt, or run.txt / config.yaml of a run that has not
  // checkpointed yet), depth previews (preview/, depth/, cost/), a seed study (seed_study.csv).
  // `frames` (may be null) are the frames the map was made from, in the order of the run (frame
  // position p is in the map when p < the manifest's next_frame), with poses in the sequence's
  // world frame; the viewer reads their images through it. Throws InputError naming the folder when
  // it is missing or holds none of the above, or three.js is missing; std::invalid_argument with
  // Check()'s message for bad options.
  MapViewer(const std::string& folder, const ViewerOptions& options,
            std::shared_ptr<const FrameSource> frames = nullptr);
  ~MapViewer();
  MapViewer(const MapViewer&) = delete;
  MapViewer& operator=(const MapViewer&) = delete;

  // Binds host:port and returns the page's URL. Throws InputError("host:port", why) when the
  // address cannot be bound (the port is taken, the host is not this machine's).
  std::string Bind();
  // Answers requests until Stop(); Bind() first.
  void Serve();
  // Makes Serve() return; safe from any thread (not from a signal handler).
  void Stop();

  const std::string& url() const;  // "" before Bind()

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace urbanmvs::viewer
