// urbanmvs view MAP [--port P] [--host H]: a local, read-only web page of a map folder (the tiles
// as a point cloud, the frames' trajectory with their images and previews, a seed study's plot and
// table), served until Ctrl-C. The viewer library does the serving; this command finds the frames
// the map was made from (the dataset its run.txt names, or the built-in synthetic street again).
#include <pthread.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <thread>
#include <vector>

#include "args.h"
#include "reconstruct_setup.h"
#include "urbanmvs/core/error.h"
#include "urbanmvs/core/log.h"
#include "urbanmvs/io/config.h"
#include "urbanmvs/io/dataset.h"
#include "urbanmvs/io/dataset_frames.h"
#include "urbanmvs/viewer/map_viewer.h"

namespace fs = std::filesystem;

namespace urbanmvs::cli {
namespace {

const char kUsage[] =
    "usage: urbanmvs view MAP [--port P] [--host H] [--quiet]\n"
    "\n"
    "Serves a web page of the folder MAP at http://127.0.0.1:P/ until Ctrl-C: the tiles of a map\n"
    "(urbanmvs reconstruct; an interrupted run shows its last checkpoint) as a point cloud, "
    "loaded\n"
    "coarse first and refined near the camera, the trajectory of the frames it was made from (the\n"
    "dataset its run.txt names must still be there) and, on a click, a frame's image, depth "
    "preview\n"
    "and cost map (urbanmvs depth DATASET --out MAP adds those), and a seed-study folder's plot "
    "and\n"
    "table. Read-only: it serves the files under MAP and nothing else.\n"
    "\n"
    "  --port P   TCP port (default 8080; 0 = any free port, printed)\n"
    "  --host H   address to listen on (default 127.0.0.1, this machine only)\n"
    "  --quiet    warnings and errors only\n";

// Frames held in memory (the synthetic street, rendered again).
class OwnedFrames : public FrameSource {
 public:
  explicit OwnedFrames(Sequence sequence) : sequence_(std::move(sequence)) {
    for (const Frame& f : sequence_.frames) {
      Frame info = f;
      info.image = info.mask = ImageU8();
      info_.push_back(std::move(info));
    }
  }
  int size() const override { return sequence_.size(); }
  Frame Info(int i) const override { return info_.at(i); }
  Frame Load(int i) const override { return sequence_.frames.at(i); }
  std::string Source() const override { return "the built-in synthetic street"; }

 private:
  Sequence sequence_;
  std::vector<Frame> info_;
};

// Log level raised to warnings for a scope (what LoadReconstructSequence says is not news here).
class QuietScope {
 public:
  QuietScope() : level_(GetLogLevel()) { SetLogLevel(std::max(level_, LogLevel::kWarning)); }
  ~QuietScope() { SetLogLevel(level_); }
  QuietScope(const QuietScope&) = delete;
  QuietScope& operator=(const QuietScope&) = delete;

 private:
  LogLevel level_;
};

// The frames named by MAP/run.txt ("dataset PATH", "frames N from A to B": what
// pipeline::Reconstructor writes) and MAP/config.yaml's dataset: section, or null (with a warning)
// when they cannot be read.
std::shared_ptr<const FrameSource> FramesOfRun(const fs::path& map) {
  std::ifstream in(map / "run.txt");
  if (!in) return nullptr;
  std::string dataset;
  int n = -1, first = -1, last = -1;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("dataset ", 0) == 0) dataset = line.substr(8);
    if (line.rfind("frames ", 0) == 0)
      std::sscanf(line.c_str(), "frames %d from %d to %d", &n, &first, &last);
  }
  try {
    std::shared_ptr<const FrameSource> frames;
    if (dataset == "synthetic street") {
      // The street `reconstruct` renders without a DATASET, rendered again (deterministic).
      LogInfo("view: rendering the synthetic street again for the frames' images");
      const char* name = "reconstruct";
      char* argv[] = {const_cast<char*>(name)};
      std::string source;
      const QuietScope quiet;
      frames = std::make_shared<OwnedFrames>(
          LoadReconstructSequence(Args(1, argv, {}), pipeline::ReconstructOptions(), &source));
    } else {
      io::DatasetOptions options;
      const fs::path config = map / "config.yaml";
      if (fs::exists(config)) io::Config::Load(config.string()).Read("dataset", &options);
      options.load_right = false;  // the page shows the frames' own images
      frames = std::make_shared<io::DatasetFrameSource>(dataset, options);
    }
    const int got = frames->size();
    const int got_first = got > 0 ? frames->Info(0).index : -1;
    const int got_last = got > 0 ? frames->Info(got - 1).index : -1;
    if (got != n || got_first != first || got_last != last) {
      LogWarning(StrCat("view: ", (map / "run.txt").string(), " says ", n, " frames from ", first,
                        " to ", last, ", ", dataset, " now gives ", got, " from ", got_first,
                        " to ", got_last, ": no trajectory"));
      return nullptr;
    }
    return frames;
  } catch (const std::exception& e) {
    LogWarning(
        StrCat("view: the frames of the map (", dataset, "): ", e.what(), ": no trajectory"));
    return nullptr;
  }
}

}  // namespace

int RunView(int argc, char** argv) {
  const Args args(argc, argv, {"port", "host"}, {"quiet"});
  if (args.Help()) {
    std::cout << kUsage;
    return 0;
  }
  if (args.Positional().size() != 1) throw UsageError("expected one MAP folder (see --help)");
  if (args.Has("quiet")) SetLogLevel(LogLevel::kWarning);
  viewer::ViewerOptions options;
  options.port = args.GetInt("port", options.port);
  options.host = args.Get("host", options.host);
  std::string error;
  if (!options.Check(&error)) throw UsageError("--" + error);
  const std::string map = args.Positional()[0];
  std::error_code ec;
  if (!fs::is_directory(map, ec)) {
    throw InputError(map, fs::exists(map, ec) ? "not a folder" : "no such folder");
  }

  viewer::MapViewer viewer(map, options, FramesOfRun(map));
  const std::string url = viewer.Bind();
  if (options.host != "127.0.0.1" && options.host != "localhost" && options.host != "::1")
    LogWarning("view: listening on " + options.host + ": every machine that reaches it sees " +
               map);

  // Ctrl-C and SIGTERM are taken by this thread (sigwait), blocked in every other, so that the
  // server stops from ordinary code, never from a signal handler. SIGUSR1: the server ended itself.
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  sigaddset(&signals, SIGUSR1);
  sigset_t previous;
  pthread_sigmask(SIG_BLOCK, &signals, &previous);
  std::atomic<bool> stopping{false};
  std::thread server([&viewer, &stopping] {
    viewer.Serve();
    if (!stopping) kill(getpid(), SIGUSR1);
  });
  std::cout << "urbanmvs view: serving " << map << " at " << url << " (Ctrl-C stops)" << std::endl;
  int signal = 0;
  sigwait(&signals, &signal);
  stopping = true;
  viewer.Stop();
  server.join();
  pthread_sigmask(SIG_SETMASK, &previous, nullptr);
  std::cout << "urbanmvs view: stopped" << std::endl;
  return 0;
}

}  // namespace urbanmvs::cli
