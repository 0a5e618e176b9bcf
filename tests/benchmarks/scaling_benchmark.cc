// Scale-out throughput: `urbanmvs-mpi` on 1, 2, 4, ... ranks over the same input, frames per second
// and parallel efficiency (fps_N / (N * fps_1)). Prints a table and writes JSON.
//
//   scaling_benchmark [--ranks 1,2,4] [--backend cpu|cuda] [--config FILE] [--dataset DIR]
//                     [--frames A:B] [--gpus G] [--reps 1] [--mpiexec PATH] [--binary PATH]
//                     [--work DIR] [--json OUT]
//
// Without --dataset the built-in synthetic street (8 frames) is reconstructed. "frames/s" is the
// launcher's own wall clock (planning, PatchMatch, fusion, exchange, merge; rank 0, after every
// rank is done); "run s" also counts mpirun's start-up. --gpus G is passed to urbanmvs-mpi: the
// k-th rank of a host uses GPU k mod G, for --backend cuda on a host with G GPUs.
// Ranks beyond the cores are oversubscribed (--oversubscribe): on a CPU-only machine more ranks
// than cores measure contention, not scaling. Runs as root (CI) are allowed.
#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>

#include "args.h"
#include "urbanmvs/core/timer.h"

namespace fs = std::filesystem;

namespace {

struct Run {
  int ranks = 0;
  int frames = 0;
  double seconds = 0;      // the launcher's wall clock (median over reps)
  double run_seconds = 0;  // mpirun's, start-up included (median over reps)
  double fps = 0;
  double efficiency = 0;
};

std::string Shell(const std::string& command, int* exit_code) {
  std::string out;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) {
    *exit_code = -1;
    return out;
  }
  std::array<char, 4096> buffer;
  size_t n;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) out.append(buffer.data(), n);
  const int status = pclose(pipe);
  *exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return out;
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

std::vector<int> ParseRanks(const std::string& text) {
  std::vector<int> ranks;
  std::stringstream s(text);
  std::string item;
  while (std::getline(s, item, ',')) {
    const int r = std::atoi(item.c_str());
    if (r < 1)
      throw urbanmvs::cli::UsageError(
          "--ranks: expected a comma-separated list of counts >= 1, got '" + text + "'");
    ranks.push_back(r);
  }
  if (ranks.empty()) throw urbanmvs::cli::UsageError("--ranks is empty");
  return ranks;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const urbanmvs::cli::Args args(argc, argv,
                                   {"ranks", "backend", "config", "dataset", "frames", "gpus",
                                    "reps", "mpiexec", "binary", "work", "json"});
    if (args.Help()) {
      std::cout << "usage: scaling_benchmark [--ranks 1,2,4] [--backend cpu|cuda] [--config FILE] "
                   "[--dataset DIR]\n"
                   "                         [--frames A:B] [--gpus G] [--reps 1] [--mpiexec PATH] "
                   "[--binary PATH]\n"
                   "                         [--work DIR] [--json OUT]\n";
      return 0;
    }
    const std::vector<int> ranks = ParseRanks(args.Get("ranks", "1,2,4"));
    const std::string backend = args.Get("backend", "cpu");
    const int gpus = args.GetInt("gpus", 0);
    const int reps = std::max(1, args.GetInt("reps", 1));
    const std::string mpiexec = args.Get("mpiexec", URBANMVS_MPIEXEC);
    const std::string binary = args.Get("binary", URBANMVS_MPI_BIN);
    const fs::path work =
        args.Get("work", (fs::temp_directory_path() / "urbanmvs_scaling").string());
    setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 1);
    setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 1);

    std::string flags = " --backend " + backend + " --quiet";
    if (gpus > 0) flags += " --gpus " + std::to_string(gpus);
    if (args.Has("config")) flags += " --config " + args.Get("config");
    if (args.Has("frames")) flags += " --frames " + args.Get("frames");
    const std::string dataset = args.Has("dataset") ? " " + args.Get("dataset") : "";

    std::vector<Run> runs;
    for (const int n : ranks) {
      Run run;
      run.ranks = n;
      std::vector<double> seconds, run_seconds;
      for (int rep = 0; rep < reps; ++rep) {
        const fs::path out = work / ("np" + std::to_string(n));
        fs::remove_all(out);
        const std::string command = mpiexec + " --oversubscribe -np " + std::to_string(n) + " " +
                                    binary + dataset + " --out " + out.string() + flags;
        const urbanmvs::Timer timer;
        int code = 0;
        const std::string output = Shell(command, &code);
        run_seconds.push_back(timer.Seconds());
        const size_t at = output.find("throughput: ");
        double fps = 0, s = 0;
        int frames = 0, r = 0;
        if (code != 0 || at == std::string::npos ||
            std::sscanf(output.c_str() + at,
                        "throughput: %lf frames/s (%d frames, %d ranks, %lf s)", &fps, &frames, &r,
                        &s) != 4) {
          std::cerr << "scaling_benchmark: `" << command << "` failed (exit " << code << "):\n"
                    << output;
          return 1;
        }
        run.frames = frames;
        seconds.push_back(s);
        fs::remove_all(out);
      }
      run.seconds = Median(seconds);
      run.run_seconds = Median(run_seconds);
      run.fps = run.frames / run.seconds;
      runs.push_back(run);
    }
    const double base = runs.front().fps / runs.front().ranks;
    for (Run& r : runs) r.efficiency = r.fps / (r.ranks * base);

    std::printf("scaling: %s, backend %s, %d rep(s), base = %d rank(s)\n",
                dataset.empty() ? "synthetic street" : dataset.c_str() + 1, backend.c_str(), reps,
                runs.front().ranks);
    std::printf("%6s %7s %10s %10s %10s %11s\n", "ranks", "frames", "seconds", "run s", "frames/s",
                "efficiency");
    for (const Run& r : runs) {
      std::printf("%6d %7d %10.2f %10.2f %10.3f %10.1f%%\n", r.ranks, r.frames, r.seconds,
                  r.run_seconds, r.fps, 100.0 * r.efficiency);
    }
    if (args.Has("json")) {
      std::ofstream json(args.Get("json"));
      json << "{\n  \"benchmark\": \"scaling\",\n  \"backend\": \"" << backend
           << "\",\n  \"input\": \"" << (dataset.empty() ? "synthetic street" : dataset.substr(1))
           << "\",\n  \"reps\": " << reps << ",\n  \"runs\": [\n";
      for (size_t i = 0; i < runs.size(); ++i) {
        const Run& r = runs[i];
        json << "    {\"ranks\": " << r.ranks << ", \"frames\": " << r.frames
             << ", \"seconds\": " << r.seconds << ", \"run_seconds\": " << r.run_seconds
             << ", \"frames_per_second\": " << r.fps << ", \"efficiency\": " << r.efficiency << "}"
             << (i + 1 < runs.size() ? "," : "") << "\n";
      }
      json << "  ]\n}\n";
      if (!json) {
        std::cerr << "scaling_benchmark: cannot write " << args.Get("json") << "\n";
        return 1;
      }
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "scaling_benchmark: " << e.what() << "\n";
    return 2;
  }
}
