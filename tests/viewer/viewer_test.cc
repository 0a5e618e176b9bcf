// `urbanmvs view` end to end. The test reconstructs a small synthetic street written in the KITTI
// layout (with the depth and cost previews `urbanmvs depth` writes) and an interrupted run of it,
// starts the binary on a free port over each, and checks with plain HTTP requests (a socket, so
// that the test sends exactly the bytes it means) the index, a tile at two levels of detail, the
// frame images, the files under the folder, and that nothing outside it is served: "..", its
// percent-encoded forms, absolute paths, symbolic links out of the folder, other methods, other
// Host headers. Then headless Chromium loads the page: the page reports how many canvas pixels its
// first pass drew, and its screenshot must not be all background. The command's one-line errors
// (missing folder, not a map folder, port taken) come last.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include "test_data.h"
#include "urbanmvs/eval/depth_preview.h"
#include "urbanmvs/io/depth_io.h"
#include "urbanmvs/io/image_io.h"
#include "urbanmvs/map/tile_map.h"
#include "urbanmvs/pipeline/reconstructor.h"
#include "urbanmvs/sim/street_io.h"
#include "urbanmvs/sim/synthetic_street.h"

namespace fs = std::filesystem;

namespace urbanmvs {
namespace {

constexpr const char kSecret[] = "not for the viewer's eyes";

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

size_t Count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// --- The maps ------------------------------------------------------------------------------------
struct Maps {
  std::string root, dataset, complete, interrupted;
  int frames = 0;
  int interrupted_next_frame = 0;
};

pipeline::ReconstructOptions SmallRun() {
  pipeline::ReconstructOptions o;
  o.patch_match.backend = mvs::Backend::kCpu;
  o.patch_match.num_scales = 2;
  o.patch_match.num_geom_iterations = 1;
  o.patch_match.num_sources = 2;
  o.patch_match.num_threads = 2;
  o.refine.num_iterations = 10;
  o.fusion.num_threads = 1;
  o.checkpoint_every = 2;
  o.checkpoint_seconds = 0;
  return o;
}

const Maps& TestMaps() {
  static const Maps maps = [] {
    Maps m;
    m.root = testing::TempDir("viewer");
    m.dataset = m.root + "/street";
    sim::SyntheticStreetOptions street;
    street.width = 160;
    street.height = 64;
    street.num_frames = 7;
    street.render_right = false;
    street.keypoints_per_frame = 0;
    sim::StreetWriteOptions write;
    write.depth = write.labels = write.keypoints = false;
    sim::WriteStreet(m.dataset, sim::GenerateStreet(street), write);

    pipeline::Reconstructor reconstructor(SmallRun());
    const Sequence sequence = reconstructor.Load(m.dataset);
    m.frames = sequence.size();
    // The complete map, with the previews of `urbanmvs depth DATASET --out MAP`.
    m.complete = m.root + "/map";
    pipeline::ReconstructCallbacks callbacks;
    callbacks.on_depth = [&](int frame, const DepthNormalMaps& d) {
      const std::string name = fs::path(sequence.frames[frame].name).stem().string();
      fs::create_directories(m.complete + "/preview");
      fs::create_directories(m.complete + "/cost");
      eval::WriteDepthPreview(m.complete + "/preview/" + name + ".png", d.depth, 1.0, 80.0);
      io::WriteColmapArray(m.complete + "/cost/" + name + ".cost.bin", d.cost);
    };
    reconstructor.Run(sequence, m.complete, m.dataset, false, callbacks);
    // A run stopped after its fifth frame: the map of that checkpoint (fusion has released the
    // points of the first frames by then).
    m.interrupted = m.root + "/interrupted";
    std::atomic<bool> cancel{false};
    pipeline::ReconstructCallbacks stop;
    stop.on_progress = [&](int done, int) { cancel = done >= 5; };
    stop.cancel = &cancel;
    const pipeline::ReconstructReport r =
        reconstructor.Run(sequence, m.interrupted, m.dataset, false, stop);
    EXPECT_TRUE(r.cancelled);
    m.interrupted_next_frame = map::MapReader(m.interrupted).next_frame();

    // Bait outside the map, and links that lead to it.
    std::ofstream(m.root + "/secret.txt") << kSecret;
    fs::create_directory_symlink(m.root, m.complete + "/link_out");
    fs::create_symlink(m.root + "/secret.txt", m.complete + "/secret_link.txt");
    fs::create_symlink("run.txt", m.complete + "/run_link.txt");  // stays inside: served
    return m;
  }();
  return maps;
}

// --- The server, as a process --------------------------------------------------------------------
struct Exit {
  int code = -1;
  std::string out, err;
};

// Runs the CLI to its end (for the commands that fail at once).
Exit RunCli(const std::string& args) {
  const std::string dir = testing::TempDir("viewer_cli");
  const std::string cmd = std::string("'") + URBANMVS_CLI + "' " + args + " >" + dir + "/out 2>" +
                          dir + "/err </dev/null";
  const int status = std::system(cmd.c_str());
  Exit e;
  e.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  e.out = ReadFile(dir + "/out");
  e.err = ReadFile(dir + "/err");
  return e;
}

class Viewer {
 public:
  // Starts `urbanmvs view folder --port port` and waits for the URL it prints.
  explicit Viewer(const std::string& folder, int port = 0) {
    int out[2];
    if (pipe(out) != 0) return;
    pid_ = fork();
    if (pid_ == 0) {
      dup2(out[1], STDOUT_FILENO);
      close(out[0]);
      close(out[1]);
      const std::string p = std::to_string(port);
      execl(URBANMVS_CLI, URBANMVS_CLI, "view", folder.c_str(), "--port", p.c_str(), "--quiet",
            static_cast<char*>(nullptr));
      _exit(127);
    }
    close(out[1]);
    FILE* f = fdopen(out[0], "r");
    char line[4096];
    const std::regex url(R"((http://127\.0\.0\.1:(\d+)/))");
    while (f != nullptr && std::fgets(line, sizeof(line), f) != nullptr) {
      std::cmatch m;
      if (std::regex_search(line, m, url)) {
        url_ = m[1];
        port_ = std::stoi(m[2]);
        break;
      }
    }
    // Keep reading (and dropping) what it prints, so that it never blocks on a full pipe.
    reader_ = std::thread([f] {
      char rest[4096];
      while (f != nullptr && std::fgets(rest, sizeof(rest), f) != nullptr) {
      }
      if (f != nullptr) std::fclose(f);
    });
  }
  // Ctrl-C, as a person stops it; returns the exit code (-1: it had to be killed).
  int Stop() {
    if (pid_ <= 0) return -1;
    kill(pid_, SIGINT);
    int status = 0;
    for (int i = 0; i < 200; ++i) {
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        pid_ = -1;
        reader_.join();
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(25));
    }
    kill(pid_, SIGKILL);
    waitpid(pid_, &status, 0);
    pid_ = -1;
    reader_.join();
    return -1;
  }
  ~Viewer() { Stop(); }

  bool started() const { return port_ > 0; }
  int port() const { return port_; }
  const std::string& url() const { return url_; }

 private:
  pid_t pid_ = -1;
  int port_ = 0;
  std::string url_;
  std::thread reader_;
};

struct Response {
  int status = 0;
  std::string headers, body;
};

// One HTTP/1.1 request over a fresh connection, the request target sent as given.
Response Request(int port, const std::string& target, const std::string& method = "GET",
                 const std::string& host = "") {
  Response r;
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<uint16_t>(port));
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof(address)) != 0) {
    close(fd);
    return r;
  }
  const std::string request = method + " " + target + " HTTP/1.1\r\nHost: " +
                              (host.empty() ? "127.0.0.1:" + std::to_string(port) : host) +
                              "\r\nConnection: close\r\n\r\n";
  if (send(fd, request.data(), request.size(), 0) != static_cast<ssize_t>(request.size())) {
    close(fd);
    return r;
  }
  std::string raw;
  char buffer[65536];
  for (ssize_t n; (n = recv(fd, buffer, sizeof(buffer), 0)) > 0;) raw.append(buffer, n);
  close(fd);
  const size_t end = raw.find("\r\n\r\n");
  if (end == std::string::npos || raw.compare(0, 9, "HTTP/1.1 ") != 0) return r;
  r.status = std::atoi(raw.c_str() + 9);
  r.headers = raw.substr(0, end);
  r.body = raw.substr(end + 4);
  return r;
}

struct LodTile {
  uint32_t n = 0, flags = 0;
  float voxel = 0;
  std::vector<float> xyz;
};

LodTile DecodeLod(const std::string& bytes) {
  LodTile t;
  if (bytes.size() < 16 || bytes.compare(0, 4, "UMVL") != 0) return t;
  std::memcpy(&t.n, bytes.data() + 4, 4);
  std::memcpy(&t.flags, bytes.data() + 8, 4);
  std::memcpy(&t.voxel, bytes.data() + 12, 4);
  const size_t expected = 16 + 12 * size_t{t.n} + ((t.flags & 1) ? 3 * size_t{t.n} : 0) +
                          ((t.flags & 2) ? 3 * size_t{t.n} : 0);
  EXPECT_EQ(bytes.size(), expected) << "n " << t.n << " flags " << t.flags;
  if (bytes.size() < 16 + 12 * size_t{t.n}) return t;
  t.xyz.resize(3 * size_t{t.n});
  std::memcpy(t.xyz.data(), bytes.data() + 16, 12 * size_t{t.n});
  return t;
}

#define REQUIRE_VIEWER()                                                                         \
  if (!URBANMVS_HAVE_VIEWER) {                                                                   \
    GTEST_SKIP() << "built without the viewer (cpp-httplib, Debian libcpp-httplib-dev, was not " \
                    "found): no `urbanmvs view`";                                                \
  }

// --- The server ----------------------------------------------------------------------------------
TEST(ViewerTest, ServesTheIndexTilesFramesAndFilesOfAMap) {
  REQUIRE_VIEWER();
  const Maps& m = TestMaps();
  Viewer viewer(m.complete);
  ASSERT_TRUE(viewer.started());
  const int port = viewer.port();

  const Response page = Request(port, "/");
  EXPECT_EQ(page.status, 200);
  EXPECT_NE(page.body.find("/viewer.js"), std::string::npos);
  EXPECT_EQ(Request(port, "/viewer.js").status, 200);
  const Response three = Request(port, "/three/build/three.module.js");
  EXPECT_EQ(three.status, 200);
  EXPECT_NE(three.body.find("REVISION"), std::string::npos);
  EXPECT_EQ(Request(port, "/three/examples/jsm/controls/OrbitControls.js").status, 200);

  // The index: every tile of the map with its voxels, every frame with a pose and its previews.
  const map::MapReader reader(m.complete);
  const std::vector<map::TileId> ids = reader.Tiles();
  ASSERT_FALSE(ids.empty());
  const Response index = Request(port, "/api/index");
  ASSERT_EQ(index.status, 200);
  EXPECT_NE(index.headers.find("application/json"), std::string::npos);
  const std::string& j = index.body;
  EXPECT_NE(j.find("\"complete\":true"), std::string::npos);
  EXPECT_EQ(Count(j, "\"x_min\":"), ids.size());
  EXPECT_EQ(Count(j, "\"center\":"), static_cast<size_t>(m.frames));
  EXPECT_EQ(Count(j, "\"in_map\":true"), static_cast<size_t>(m.frames));
  EXPECT_EQ(Count(j, "/depth.png\""), static_cast<size_t>(m.frames));
  EXPECT_EQ(Count(j, "/cost.png\""), static_cast<size_t>(m.frames));
  EXPECT_NE(j.find("\"frames_from\":\"" + fs::canonical(m.dataset).string()), std::string::npos);
  EXPECT_NE(j.find("\"path\":\"run.txt\""), std::string::npos);
  EXPECT_EQ(j.find("secret_link"), std::string::npos) << "a link out of the folder is listed";

  // A tile at the map's voxel size is the tile; at 1 m fewer points, all inside the tile.
  const map::TileCloud tile = reader.ReadTile(ids[0]);
  const std::string tile_url =
      "/api/tile/" + std::to_string(ids[0].x) + "/" + std::to_string(ids[0].y);
  const Response fine = Request(port, tile_url + "?voxel=0.1");
  ASSERT_EQ(fine.status, 200);
  const LodTile full = DecodeLod(fine.body);
  EXPECT_EQ(full.n, tile.cloud.size());
  EXPECT_EQ(full.flags, (tile.cloud.HasColors() ? 1u : 0u) | (tile.cloud.HasNormals() ? 2u : 0u));
  const Response coarse_response = Request(port, tile_url + "?voxel=1");
  ASSERT_EQ(coarse_response.status, 200);
  const LodTile coarse = DecodeLod(coarse_response.body);
  EXPECT_GT(coarse.n, 0u);
  EXPECT_LT(coarse.n, full.n);
  EXPECT_FLOAT_EQ(coarse.voxel, 1.0f);
  for (uint32_t i = 0; i < coarse.n; ++i) {
    EXPECT_GE(coarse.xyz[3 * i], tile.x_min - 1e-3);
    EXPECT_LE(coarse.xyz[3 * i], tile.x_min + tile.size + 1e-3);
    EXPECT_GE(coarse.xyz[3 * i + 1], tile.y_min - 1e-3);
    EXPECT_LE(coarse.xyz[3 * i + 1], tile.y_min + tile.size + 1e-3);
  }
  EXPECT_EQ(Request(port, "/api/tile/999/999?voxel=1").status, 404);
  EXPECT_EQ(Request(port, tile_url + "?voxel=abc").status, 400);

  // The frames: the dataset's image, the depth preview and the cost map, as PNG.
  for (const char* what : {"image", "depth", "cost"}) {
    const Response png = Request(port, std::string("/api/frame/1/") + what + ".png");
    ASSERT_EQ(png.status, 200) << what << ": " << png.body;
    const std::string path = m.root + "/frame_" + what + ".png";
    std::ofstream(path, std::ios::binary) << png.body;
    const io::ImageInfo info = io::ReadImageInfo(path);
    EXPECT_EQ(info.width, 160) << what;
    EXPECT_EQ(info.height, 64) << what;
  }
  EXPECT_EQ(Request(port, "/api/frame/99/image.png").status, 404);

  // Files under the folder, a link that stays inside included.
  const Response run = Request(port, "/files/run.txt");
  EXPECT_EQ(run.status, 200);
  EXPECT_EQ(run.body, ReadFile(m.complete + "/run.txt"));
  EXPECT_EQ(Request(port, "/files/run_link.txt").body, run.body);
  EXPECT_EQ(Request(port, "/files/config.yaml").status, 200);
  EXPECT_EQ(Request(port, "/files/preview/000001.png").status, 200);
  EXPECT_EQ(Request(port, "/files/run.txt", "HEAD").status, 200);
  EXPECT_EQ(viewer.Stop(), 0) << "Ctrl-C stops it cleanly";
}

TEST(ViewerTest, RefusesEverythingOutsideTheFolder) {
  REQUIRE_VIEWER();
  const Maps& m = TestMaps();
  Viewer viewer(m.complete);
  ASSERT_TRUE(viewer.started());
  const int port = viewer.port();
  struct Case {
    const char* target;
    int status;
  };
  const Case cases[] = {
      {"/files/../secret.txt", 403},
      {"/files/%2e%2e/secret.txt", 403},
      {"/files/%2E%2E%2Fsecret.txt", 403},
      {"/files/.%2e/.%2e/secret.txt", 403},
      {"/files/preview/../../secret.txt", 403},
      {"/files//etc/passwd", 403},  // absolute
      {"/files/%2Fetc%2Fpasswd", 403},
      {"/files/link_out/secret.txt", 403},    // a folder link out of the map
      {"/files/secret_link.txt", 403},        // a file link out of the map
      {"/files/%252e%252e/secret.txt", 404},  // decoded once: a name, not ".."
      {"/../secret.txt", 404},
      {"/%2e%2e/secret.txt", 404},
      {"/files/", 404},
      {"/files/preview", 404},  // a folder: no listing
      {"/files/preview/", 404},
      {"/three/../../../etc/passwd", 404},
      {"/three/three.js", 404},  // only the files the page imports
  };
  for (const Case& c : cases) {
    const Response r = Request(port, c.target);
    EXPECT_EQ(r.status, c.status) << c.target;
    EXPECT_EQ(r.body.find(kSecret), std::string::npos) << c.target;
    EXPECT_EQ(r.body.find("root:"), std::string::npos) << c.target;
  }
  EXPECT_EQ(Request(port, "/api/index", "POST").status, 405);
  EXPECT_EQ(Request(port, "/files/run.txt", "PUT").status, 405);
  EXPECT_EQ(Request(port, "/files/run.txt", "DELETE").status, 405);
  EXPECT_EQ(Request(port, "/api/index", "GET", "evil.example").status, 403) << "DNS rebinding";
  EXPECT_EQ(Request(port, "/api/index", "GET", "localhost:" + std::to_string(port)).status, 200);
}

TEST(ViewerTest, AnInterruptedMapShowsItsLastCheckpoint) {
  REQUIRE_VIEWER();
  const Maps& m = TestMaps();
  ASSERT_GT(m.interrupted_next_frame, 0);
  ASSERT_LT(m.interrupted_next_frame, m.frames);
  Viewer viewer(m.interrupted);
  ASSERT_TRUE(viewer.started());
  const Response index = Request(viewer.port(), "/api/index");
  ASSERT_EQ(index.status, 200);
  const std::string& j = index.body;
  EXPECT_NE(j.find("\"complete\":false"), std::string::npos);
  EXPECT_NE(j.find("\"next_frame\":" + std::to_string(m.interrupted_next_frame)),
            std::string::npos);
  EXPECT_EQ(Count(j, "\"in_map\":true"), static_cast<size_t>(m.interrupted_next_frame));
  EXPECT_EQ(Count(j, "\"in_map\":false"), static_cast<size_t>(m.frames - m.interrupted_next_frame));
  const map::MapReader reader(m.interrupted);
  ASSERT_FALSE(reader.Tiles().empty());
  EXPECT_EQ(Count(j, "\"x_min\":"), reader.Tiles().size());
  const map::TileId id = reader.Tiles().at(0);
  const Response tile = Request(viewer.port(), "/api/tile/" + std::to_string(id.x) + "/" +
                                                   std::to_string(id.y) + "?voxel=0.5");
  ASSERT_EQ(tile.status, 200);
  EXPECT_GT(DecodeLod(tile.body).n, 0u);
  // No previews in this folder: the index says so rather than pointing at files that are not there.
  EXPECT_EQ(Count(j, "\"depth\":null"), static_cast<size_t>(m.frames));
}

// --- The page in a browser -----------------------------------------------------------------------
std::string FindChromium() {
  for (const char* p : {"/usr/bin/chromium", "/usr/bin/chromium-browser", "/usr/bin/google-chrome"})
    if (fs::exists(p)) return p;
  return "";
}

// Chromium headless on `url`; `what` is --dump-dom or --screenshot=PATH. Returns stdout.
std::string Chromium(const std::string& chromium, const std::string& url, const std::string& what,
                     const std::string& extra_flags) {
  const std::string dir = testing::TempDir("viewer_chromium");
  const std::string cmd =
      "timeout 90 '" + chromium +
      "' --headless --no-sandbox --disable-gpu --disable-quic --no-first-run"
      " --disable-background-networking --disable-component-update --disable-sync"
      " --disable-dev-shm-usage --user-data-dir=" +
      dir + "/profile " + extra_flags + " --window-size=960,600 --virtual-time-budget=20000 " +
      what + " '" + url + "' >" + dir + "/out 2>" + dir + "/err";
  std::system(cmd.c_str());
  return ReadFile(dir + "/out");
}

TEST(ViewerTest, HeadlessChromiumDrawsTheMap) {
  REQUIRE_VIEWER();
  const std::string chromium = FindChromium();
  if (chromium.empty()) GTEST_SKIP() << "no Chromium (Debian: apt-get install chromium)";
  const Maps& m = TestMaps();
  Viewer viewer(m.complete);
  ASSERT_TRUE(viewer.started());
  const size_t tiles = map::MapReader(m.complete).Tiles().size();

  // Software WebGL: SwiftShader through ANGLE, which Chromium enables only when told to.
  std::string flags = "--use-angle=swiftshader --enable-unsafe-swiftshader";
  std::string dom = Chromium(chromium, viewer.url(), "--dump-dom", flags);
  if (dom.find("data-ready") == std::string::npos) {
    flags = "";
    dom = Chromium(chromium, viewer.url(), "--dump-dom", flags);
  }
  ASSERT_NE(dom.find("<body"), std::string::npos) << "Chromium printed no page";
  if (dom.find("no WebGL") != std::string::npos) GTEST_SKIP() << "Chromium has no WebGL here";
  std::smatch match;
  ASSERT_TRUE(std::regex_search(dom, match, std::regex(R"re(data-drawn="(\d+)")re")))
      << "the page never finished its first pass:\n"
      << dom.substr(0, 2000);
  const long drawn = std::stol(match[1]);
  EXPECT_GT(drawn, 5000) << "pixels drawn of 960 x 600";
  ASSERT_TRUE(std::regex_search(dom, match, std::regex(R"re(data-tiles="(\d+)")re")));
  EXPECT_EQ(std::stoul(match[1]), tiles);
  ASSERT_TRUE(std::regex_search(dom, match, std::regex(R"re(data-points="(\d+)")re")));
  EXPECT_GT(std::stol(match[1]), 200) << "points of the first (coarse) pass";

  const std::string shot = m.root + "/viewer.png";
  Chromium(chromium, viewer.url(), "--screenshot=" + shot, flags);
  ASSERT_TRUE(fs::exists(shot)) << "no screenshot";
  const ImageU8 image = io::ReadImage(shot);
  ASSERT_EQ(image.channels(), 3);
  // Not background (#16191d) and not the panels' grey: points of the map's colours.
  size_t not_background = 0;
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      const int d = std::abs(image(x, y, 0) - 22) + std::abs(image(x, y, 1) - 25) +
                    std::abs(image(x, y, 2) - 29);
      not_background += d > 24;
    }
  }
  EXPECT_GT(not_background, 5000u) << shot;
  std::printf("screenshot: %s (%zu of %d pixels not background; the page counted %ld)\n",
              shot.c_str(), not_background, image.width() * image.height(), drawn);
}

// --- The command's errors
// --------------------------------------------------------------------------
TEST(ViewerTest, ErrorsAreOneLineNamingThePathOrThePort) {
  REQUIRE_VIEWER();
  const Maps& m = TestMaps();
  const Exit missing = RunCli("view " + m.root + "/nowhere --port 0");
  EXPECT_EQ(missing.code, 1);
  EXPECT_EQ(Count(missing.err, "\n"), 1u) << missing.err;
  EXPECT_NE(missing.err.find(m.root + "/nowhere: no such folder"), std::string::npos)
      << missing.err;

  const Exit not_map = RunCli("view " + m.dataset + " --port 0");
  EXPECT_EQ(not_map.code, 1);
  EXPECT_EQ(Count(not_map.err, "\n"), 1u) << not_map.err;
  EXPECT_NE(not_map.err.find(m.dataset + ": not a map folder"), std::string::npos) << not_map.err;

  Viewer first(m.complete);
  ASSERT_TRUE(first.started());
  const Exit taken = RunCli("view " + m.complete + " --port " + std::to_string(first.port()));
  EXPECT_EQ(taken.code, 1);
  EXPECT_EQ(Count(taken.err, "\n"), 1u) << taken.err;
  EXPECT_NE(taken.err.find("127.0.0.1:" + std::to_string(first.port()) + ": cannot listen there"),
            std::string::npos)
      << taken.err;
  EXPECT_EQ(Request(first.port(), "/api/index").status, 200) << "the first one still serves";

  const Exit usage = RunCli("view");
  EXPECT_EQ(usage.code, 2);
}

}  // namespace
}  // namespace urbanmvs
