// Communicator over MPI_COMM_WORLD: the one file of UrbanMVS that calls MPI.
#include <mpi.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <stdexcept>

#include "urbanmvs/core/log.h"
#include "urbanmvs/distributed/communicator.h"

namespace urbanmvs::distributed {
namespace {

// MPI counts are int: larger messages go in pieces of at most this many bytes.
constexpr uint64_t kMaxPiece = uint64_t{1} << 30;

void Check(int code, const char* what) {
  if (code == MPI_SUCCESS) return;
  char text[MPI_MAX_ERROR_STRING];
  int length = 0;
  MPI_Error_string(code, text, &length);
  throw std::runtime_error(StrCat(what, " failed: ", std::string(text, length)));
}

class MpiCommunicator : public Communicator {
 public:
  MpiCommunicator(int* argc, char*** argv) {
    Check(MPI_Init(argc, argv), "MPI_Init");
    // Errors come back as codes (and become exceptions) instead of aborting inside MPI.
    MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
    MPI_Comm host;
    Check(MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, rank_, MPI_INFO_NULL, &host),
          "MPI_Comm_split_type");
    MPI_Comm_rank(host, &local_rank_);
    MPI_Comm_free(&host);
  }
  ~MpiCommunicator() override { MPI_Finalize(); }

  int rank() const override { return rank_; }
  int size() const override { return size_; }
  int local_rank() const override { return local_rank_; }

  void Send(int destination, int tag, const std::string& bytes) override {
    const uint64_t n = bytes.size();
    Check(MPI_Send(&n, 1, MPI_UINT64_T, destination, tag, MPI_COMM_WORLD), "MPI_Send");
    for (uint64_t at = 0; at < n; at += kMaxPiece) {
      const int piece = static_cast<int>(std::min(kMaxPiece, n - at));
      Check(MPI_Send(bytes.data() + at, piece, MPI_BYTE, destination, tag, MPI_COMM_WORLD),
            "MPI_Send");
    }
  }

  std::string Receive(int source, int tag) override {
    uint64_t n = 0;
    Check(MPI_Recv(&n, 1, MPI_UINT64_T, source, tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE),
          "MPI_Recv");
    std::string bytes(n, '\0');
    for (uint64_t at = 0; at < n; at += kMaxPiece) {
      const int piece = static_cast<int>(std::min(kMaxPiece, n - at));
      Check(MPI_Recv(bytes.data() + at, piece, MPI_BYTE, source, tag, MPI_COMM_WORLD,
                     MPI_STATUS_IGNORE),
            "MPI_Recv");
    }
    return bytes;
  }

  std::vector<std::string> AllToAll(const std::vector<std::string>& outgoing) override {
    if (static_cast<int>(outgoing.size()) != size_) {
      throw std::invalid_argument(
          StrCat("AllToAll: ", outgoing.size(), " messages for ", size_, " ranks"));
    }
    std::vector<uint64_t> send_sizes(size_), receive_sizes(size_);
    for (int r = 0; r < size_; ++r) send_sizes[r] = outgoing[r].size();
    Check(MPI_Alltoall(send_sizes.data(), 1, MPI_UINT64_T, receive_sizes.data(), 1, MPI_UINT64_T,
                       MPI_COMM_WORLD),
          "MPI_Alltoall");
    std::vector<std::string> incoming(size_);
    std::vector<MPI_Request> requests;
    for (int r = 0; r < size_; ++r) {
      incoming[r].resize(receive_sizes[r]);
      for (uint64_t at = 0; at < receive_sizes[r]; at += kMaxPiece) {
        requests.emplace_back();
        const int piece = static_cast<int>(std::min(kMaxPiece, receive_sizes[r] - at));
        Check(MPI_Irecv(incoming[r].data() + at, piece, MPI_BYTE, r, kAllToAllTag, MPI_COMM_WORLD,
                        &requests.back()),
              "MPI_Irecv");
      }
    }
    for (int r = 0; r < size_; ++r) {
      for (uint64_t at = 0; at < send_sizes[r]; at += kMaxPiece) {
        requests.emplace_back();
        const int piece = static_cast<int>(std::min(kMaxPiece, send_sizes[r] - at));
        // MPI_Isend takes a non-const buffer in old MPI versions; it does not write to it.
        Check(MPI_Isend(const_cast<char*>(outgoing[r].data()) + at, piece, MPI_BYTE, r,
                        kAllToAllTag, MPI_COMM_WORLD, &requests.back()),
              "MPI_Isend");
      }
    }
    Check(MPI_Waitall(static_cast<int>(requests.size()), requests.data(), MPI_STATUSES_IGNORE),
          "MPI_Waitall");
    return incoming;
  }

  std::vector<std::string> AllGather(const std::string& bytes) override {
    return AllToAll(std::vector<std::string>(size_, bytes));
  }

  void Barrier() override { Check(MPI_Barrier(MPI_COMM_WORLD), "MPI_Barrier"); }

  [[noreturn]] void Abort(const std::string& message) override {
    std::cerr << message << std::endl;
    MPI_Abort(MPI_COMM_WORLD, 1);
    std::abort();  // MPI_Abort does not return; this is for the compiler
  }

 private:
  static constexpr int kAllToAllTag = 32000;  // above the tags the launcher uses
  int rank_ = 0;
  int size_ = 1;
  int local_rank_ = 0;
};

}  // namespace

std::unique_ptr<Communicator> CreateMpiCommunicator(int* argc, char*** argv) {
  return std::make_unique<MpiCommunicator>(argc, argv);
}

}  // namespace urbanmvs::distributed
