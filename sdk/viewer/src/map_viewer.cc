#include "urbanmvs/viewer/map_viewer.h"

#include <httplib.h>
#include <sys/socket.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <thread>

#include "map_folder.h"
#include "path_guard.h"
#include "urbanmvs/core/error.h"
#include "urbanmvs/core/log.h"
#include "web_assets.h"

namespace fs = std::filesystem;

namespace urbanmvs::viewer {
namespace {

// The three.js files the page imports. OrbitControls imports "../../../build/three.module.js",
// which resolves to the first one: the page and the controls share one instance of three.js.
const char* const kThreeFiles[] = {"build/three.module.js",
                                   "examples/jsm/controls/OrbitControls.js"};

std::string MimeOf(const fs::path& path) {
  std::string ext = path.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".png") return "image/png";
  if (ext == ".jpg" || ext == ".jpeg") return "image/jpeg";
  if (ext == ".csv") return "text/csv; charset=utf-8";
  if (ext == ".json") return "application/json";
  // Text the page shows; never as HTML or script (a file in the folder must not run as the page).
  if (ext == ".txt" || ext == ".yaml" || ext == ".yml" || ext == ".md" || ext == ".html" ||
      ext == ".htm" || ext == ".svg" || ext == ".js")
    return "text/plain; charset=utf-8";
  return "application/octet-stream";  // PCD, PLY, LAS, .bin, .umvc: downloads
}

bool IsLoopback(const std::string& host) {
  return host == "127.0.0.1" || host == "localhost" || host == "::1" || host.rfind("127.", 0) == 0;
}

void Fail(httplib::Response& res, int status, const std::string& message) {
  res.status = status;
  res.set_content(message + "\n", "text/plain; charset=utf-8");
}

// A file streamed from disk (a PCD tile can be large), read only while the response is written.
void SendFile(httplib::Response& res, const fs::path& path, const std::string& mime = "") {
  std::error_code ec;
  const uintmax_t size = fs::file_size(path, ec);
  auto in = std::make_shared<std::ifstream>(path, std::ios::binary);
  if (ec || !*in) return Fail(res, 404, "cannot read " + path.filename().string());
  res.set_content_provider(static_cast<size_t>(size), mime.empty() ? MimeOf(path) : mime,
                           [in](size_t offset, size_t length, httplib::DataSink& sink) {
                             char buffer[1 << 16];
                             in->seekg(static_cast<std::streamoff>(offset));
                             const size_t n = std::min(length, sizeof(buffer));
                             in->read(buffer, static_cast<std::streamsize>(n));
                             const std::streamsize got = in->gcount();
                             if (got <= 0) return false;
                             return sink.write(buffer, static_cast<size_t>(got));
                           });
}

}  // namespace

bool ViewerOptions::Check(std::string* error) const {
  if (host.empty()) {
    *error = "host: empty (127.0.0.1 serves this machine only)";
    return false;
  }
  if (port < 0 || port > 65535) {
    *error = "port: " + std::to_string(port) + " is not in [0, 65535]";
    return false;
  }
  return true;
}

struct MapViewer::Impl {
  ViewerOptions options;
  std::unique_ptr<internal::MapFolder> folder;
  fs::path three_dir;
  httplib::Server server;
  std::string url;
  int port = 0;
  bool bound = false;
  std::atomic<bool> serving{false}, stop_requested{false};

  void Routes();
  bool HostAllowed(const httplib::Request& req) const;
};

bool MapViewer::Impl::HostAllowed(const httplib::Request& req) const {
  if (!IsLoopback(options.host)) return true;  // served to the network on purpose
  const std::string host = req.get_header_value("Host");
  const std::string p = ":" + std::to_string(port);
  for (const char* name : {"127.0.0.1", "localhost", "[::1]"}) {
    if (host == std::string(name) + p || host == name) return true;
  }
  return false;
}

void MapViewer::Impl::Routes() {
  server.set_pre_routing_handler([this](const httplib::Request& req, httplib::Response& res) {
    res.set_header("X-Content-Type-Options", "nosniff");
    res.set_header("Cache-Control", "no-store");
    if (req.method != "GET" && req.method != "HEAD") {
      res.set_header("Allow", "GET, HEAD");
      Fail(res, 405, "read-only: GET and HEAD only");
      return httplib::Server::HandlerResponse::Handled;
    }
    if (!HostAllowed(req)) {
      Fail(res, 403, "unknown Host header (this server answers " + url + " only)");
      return httplib::Server::HandlerResponse::Handled;
    }
    return httplib::Server::HandlerResponse::Unhandled;
  });
  server.set_exception_handler(
      [](const httplib::Request&, httplib::Response& res, std::exception_ptr ep) {
        try {
          std::rethrow_exception(ep);
        } catch (const std::exception& e) {
          Fail(res, 500, e.what());
        } catch (...) {
          Fail(res, 500, "unknown error");
        }
      });

  // The page.
  server.Get(R"(/|/index\.html|/viewer\.js|/viewer\.css)",
             [](const httplib::Request& req, httplib::Response& res) {
               const internal::WebAsset* a = internal::FindWebAsset(req.path);
               if (a == nullptr) return Fail(res, 404, "not found");
               res.set_header("Content-Security-Policy",
                              "default-src 'self'; img-src 'self' blob: data:; "
                              "style-src 'self' 'unsafe-inline'");
               res.set_content(reinterpret_cast<const char*>(a->data), a->size, a->mime);
             });
  server.Get(R"(/three/(.+))", [this](const httplib::Request& req, httplib::Response& res) {
    for (const char* f : kThreeFiles) {
      if (req.matches[1] != f) continue;
      return SendFile(res, three_dir / f, "text/javascript; charset=utf-8");
    }
    Fail(res, 404, "not found");
  });

  // The folder.
  server.Get("/api/index", [this](const httplib::Request&, httplib::Response& res) {
    res.set_content(folder->IndexJson(), "application/json");
  });
  server.Get(
      R"(/api/tile/(-?\d+)/(-?\d+))", [this](const httplib::Request& req, httplib::Response& res) {
        double voxel = 0;
        if (req.has_param("voxel")) {
          const std::string v = req.get_param_value("voxel");
          char* end = nullptr;
          voxel = std::strtod(v.c_str(), &end);
          if (v.empty() || *end != '\0' || !std::isfinite(voxel) || voxel < 0 || voxel > 1e4)
            return Fail(res, 400, "voxel: expected metres in [0, 10000], got '" + v + "'");
        }
        std::string error;
        const auto bytes = folder->TileLod(std::atoi(req.matches[1].str().c_str()),
                                           std::atoi(req.matches[2].str().c_str()), voxel, &error);
        if (!bytes) return Fail(res, 404, error);
        res.set_content(*bytes, "application/octet-stream");
      });
  server.Get(R"(/api/frame/(\d{1,9})/(image|depth|cost)\.png)",
             [this](const httplib::Request& req, httplib::Response& res) {
               const int i = std::atoi(req.matches[1].str().c_str());
               const std::string what = req.matches[2];
               std::string error;
               const auto png = what == "image"   ? folder->FrameImage(i, &error)
                                : what == "depth" ? folder->FrameDepth(i, &error)
                                                  : folder->FrameCost(i, &error);
               if (!png) return Fail(res, 404, error);
               res.set_content(*png, "image/png");
             });
  server.Get(R"(/files/(.*))", [this](const httplib::Request& req, httplib::Response& res) {
    fs::path path;
    switch (internal::ResolveUnder(folder->root(), req.matches[1], &path)) {
      case internal::PathCheck::kForbidden:
        return Fail(res, 403, "outside the served folder");
      case internal::PathCheck::kNotFound:
        return Fail(res, 404, "not found (the viewer lists no folders)");
      case internal::PathCheck::kOk:
        return SendFile(res, path);
    }
  });
}

MapViewer::MapViewer(const std::string& folder, const ViewerOptions& options,
                     std::shared_ptr<const FrameSource> frames)
    : impl_(std::make_unique<Impl>()) {
  std::string error;
  if (!options.Check(&error)) throw std::invalid_argument(error);
  impl_->options = options;
  impl_->three_dir = options.three_js_dir.empty() ? URBANMVS_THREE_JS_DIR : options.three_js_dir;
  for (const char* f : kThreeFiles) {
    std::error_code ec;
    if (!fs::is_regular_file(impl_->three_dir / f, ec)) {
      throw InputError((impl_->three_dir / f).string(),
                       "three.js is missing (Debian: apt-get install libjs-three)");
    }
  }
  impl_->folder = std::make_unique<internal::MapFolder>(folder, std::move(frames));
  impl_->Routes();
}

MapViewer::~MapViewer() { Stop(); }

std::string MapViewer::Bind() {
  Impl& m = *impl_;
  const std::string address = m.options.host + ":" + std::to_string(m.options.port);
  // httplib's default sets SO_REUSEPORT too, with which a second server would share a port that is
  // taken instead of failing.
  m.server.set_socket_options([](socket_t sock) {
    int yes = 1;
    setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof(yes));
  });
  if (m.options.port == 0) {
    m.port = m.server.bind_to_any_port(m.options.host);
    if (m.port <= 0) throw InputError(address, "cannot listen there (is the host this machine?)");
  } else {
    if (!m.server.bind_to_port(m.options.host, m.options.port)) {
      throw InputError(address, "cannot listen there: the port is taken (try --port " +
                                    std::to_string(m.options.port + 1) +
                                    ") or the host is not this machine's");
    }
    m.port = m.options.port;
  }
  const std::string host =
      m.options.host.find(':') != std::string::npos ? "[" + m.options.host + "]" : m.options.host;
  m.url = "http://" + host + ":" + std::to_string(m.port) + "/";
  m.bound = true;
  return m.url;
}

void MapViewer::Serve() {
  Impl& m = *impl_;
  if (!m.bound) throw std::logic_error("MapViewer::Serve before Bind");
  m.serving = true;
  if (!m.stop_requested) m.server.listen_after_bind();
  m.serving = false;
}

void MapViewer::Stop() {
  if (impl_ == nullptr) return;
  Impl& m = *impl_;
  m.stop_requested = true;
  // httplib's stop() does nothing until the server runs: wait for a Serve() that is starting.
  for (int i = 0; i < 400 && m.serving && !m.server.is_running(); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  m.server.stop();
}

const std::string& MapViewer::url() const { return impl_->url; }

}  // namespace urbanmvs::viewer
