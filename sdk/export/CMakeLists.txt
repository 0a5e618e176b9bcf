# Map export: binary PCD per tile through PCL's io (the only target linking it; a leaf used by the
# CLI, so the binaries of the GPU machines need no pcl_io), PLY through io, LAS 1.4 written here,
# and Autoware's metadata/projector files from map.
#
# PCL's imported targets (PCL_IO_LIBRARIES = pcl_io) carry VTK's whole link interface, and VTK::mpi
# names MPI::MPI_C, which does not exist in a project without the C language: linking the targets
# fails at generate time and would put VTK, Qt and MPI on every consumer's link line. The library
# files themselves record what they need (DT_NEEDED), so link those.
if(URBANMVS_BUILD_EXPORT)
  urbanmvs_add_library(export
    SOURCES src/las_writer.cc src/map_export.cc src/pcd_writer.cc
    PUBLIC_DEPS urbanmvs::map
    PRIVATE_DEPS urbanmvs::io)
  foreach(pcl_target ${PCL_IO_LIBRARIES} ${PCL_COMMON_LIBRARIES})
    target_link_libraries(urbanmvs_export PRIVATE $<TARGET_LINKER_FILE:${pcl_target}>)
  endforeach()
  target_include_directories(urbanmvs_export SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
  target_compile_definitions(urbanmvs_export PRIVATE ${PCL_DEFINITIONS})
endif()
