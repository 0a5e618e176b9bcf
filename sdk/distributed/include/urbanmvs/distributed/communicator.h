// The few collective operations a distributed run needs, on byte strings. The MPI implementation
// (CreateMpiCommunicator, built when MPI is found) is the only code that calls MPI, so everything
// else is plain C++ and testable without it.
#pragma once

#include <memory>
#include <string>
#include <vector>

namespace urbanmvs::distributed {

class Communicator {
 public:
  virtual ~Communicator() = default;

  virtual int rank() const = 0;
  virtual int size() const = 0;
  // This rank's index among the ranks on its host (0 .. ranks per host - 1).
  virtual int local_rank() const = 0;

  // Point to point, blocking; messages between two ranks with the same tag arrive in order.
  virtual void Send(int destination, int tag, const std::string& bytes) = 0;
  virtual std::string Receive(int source, int tag) = 0;
  // Every rank passes one string per destination rank; returns, per source rank, what it sent to
  // this rank. Any size (messages over 2 GiB are split).
  virtual std::vector<std::string> AllToAll(const std::vector<std::string>& outgoing) = 0;
  // Every rank's `bytes`, by rank, on every rank.
  virtual std::vector<std::string> AllGather(const std::string& bytes) = 0;
  virtual void Barrier() = 0;
  // Stops every rank of the run with exit code 1 after printing `message` to stderr; for the
  // launcher's error path only (library code throws).
  [[noreturn]] virtual void Abort(const std::string& message) = 0;
};

// Initializes MPI (MPI_Init; MPI_Finalize when the communicator is destroyed) over MPI_COMM_WORLD.
// Throws std::runtime_error if MPI cannot start.
std::unique_ptr<Communicator> CreateMpiCommunicator(int* argc, char*** argv);

}  // namespace urbanmvs::distributed
