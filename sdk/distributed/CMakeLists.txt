# Scale-out over MPI ranks. urbanmvs::distributed is plain C++ (the shard plan, tile ownership, the
# border-point wire format, maps parked on disk, GPU per rank; map::MergeMaps joins the shard maps)
# and always built; the MPI communicator and the `urbanmvs-mpi` launcher are built when MPI is found.
urbanmvs_add_library(distributed
  SOURCES src/shard_plan.cc src/point_exchange.cc src/map_spill.cc src/device_binding.cc
  PUBLIC_DEPS urbanmvs::core urbanmvs::mvs urbanmvs::map
  PRIVATE_DEPS urbanmvs::io)

find_package(MPI COMPONENTS CXX)
if(MPI_CXX_FOUND)
  add_library(urbanmvs_distributed_mpi STATIC src/mpi_communicator.cc)
  target_link_libraries(urbanmvs_distributed_mpi PUBLIC urbanmvs_distributed PRIVATE MPI::MPI_CXX)
  urbanmvs_set_warnings(urbanmvs_distributed_mpi)

  # urbanmvs-mpi: `reconstruct` sharded over MPI ranks. Without PCL (like urbanmvs-gpu), so it runs
  # on the GPU machines; the map is exported with `urbanmvs export`.
  add_executable(urbanmvs-mpi mpi/urbanmvs_mpi_main.cc mpi/sharded_reconstruct.cc)
  target_link_libraries(urbanmvs-mpi PRIVATE urbanmvs_distributed_mpi urbanmvs_cli_setup urbanmvs::gpu)
  urbanmvs_set_warnings(urbanmvs-mpi)
  install(TARGETS urbanmvs-mpi RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  message(STATUS "UrbanMVS: MPI launcher urbanmvs-mpi ON (${MPIEXEC_EXECUTABLE})")
else()
  message(STATUS "UrbanMVS: MPI not found; urbanmvs-mpi is not built")
endif()
