// urbanmvs-mpi: `mpirun -np N urbanmvs-mpi [DATASET] --out MAP_DIR ...`. A failure on any rank
// stops the whole run (MPI_Abort) with one line naming the rank and the problem.
#include <exception>
#include <iostream>

#include "args.h"
#include "sharded_reconstruct.h"
#include "urbanmvs/core/log.h"

int main(int argc, char** argv) {
  std::unique_ptr<urbanmvs::distributed::Communicator> comm;
  try {
    comm = urbanmvs::distributed::CreateMpiCommunicator(&argc, &argv);
  } catch (const std::exception& e) {
    std::cerr << "urbanmvs-mpi: error: " << e.what() << "\n";
    return 1;
  }
  const std::string rank =
      urbanmvs::StrCat("urbanmvs-mpi: rank ", comm->rank(), " of ", comm->size(), ": ");
  try {
    return urbanmvs::distributed::RunShardedReconstruct(argc, argv, *comm);
  } catch (const urbanmvs::cli::UsageError& e) {
    comm->Abort(rank + e.what() + " (see --help)");
  } catch (const std::exception& e) {
    comm->Abort(rank + "error: " + e.what());
  }
}
