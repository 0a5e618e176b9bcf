# Scale-out: the shard plan, tile ownership, the border-point format, the merge of shard maps, the
# spilled maps, the GPU of each rank, the exactness of a shard's PatchMatch, and (with MPI)
# `mpirun -np 2` / `-np 1 urbanmvs-mpi` against `urbanmvs reconstruct`.
urbanmvs_add_test(distributed_test
  SOURCES shard_plan_test.cc point_exchange_test.cc map_merge_test.cc map_spill_test.cc
          shard_exactness_test.cc
  DEPS urbanmvs::distributed urbanmvs::map urbanmvs::mvs urbanmvs::refine urbanmvs::sim TIMEOUT 600)

if(TARGET urbanmvs-mpi AND TARGET urbanmvs-gpu)
  urbanmvs_add_test(mpi_reconstruct_test SOURCES mpi_reconstruct_test.cc DEPS urbanmvs::distributed urbanmvs::map TIMEOUT 600)
  target_compile_definitions(mpi_reconstruct_test PRIVATE
    URBANMVS_MPIEXEC="${MPIEXEC_EXECUTABLE}"
    URBANMVS_MPI_BIN="$<TARGET_FILE:urbanmvs-mpi>"
    URBANMVS_CLI_BIN="$<TARGET_FILE:urbanmvs-gpu>")
  add_dependencies(mpi_reconstruct_test urbanmvs-mpi urbanmvs-gpu)
  # CI runs as root: OpenMPI refuses to start then unless told.
  set_property(TEST mpi_reconstruct_test APPEND PROPERTY ENVIRONMENT
    OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1)
endif()
