// `urbanmvs-mpi`: `urbanmvs reconstruct` sharded over the ranks of a Communicator.
#pragma once

#include "urbanmvs/distributed/communicator.h"

namespace urbanmvs::distributed {

// Runs on every rank with the same arguments (argv[0] is the program's name). Returns the exit
// code; throws (UsageError, InputError, ...) on this rank's failure, which the caller turns into
// Communicator::Abort.
int RunShardedReconstruct(int argc, char** argv, Communicator& comm);

}  // namespace urbanmvs::distributed
