# The tile map: partition, voxel statistics, the memory budget, commits, damaged files, geodesy and
# Autoware's files, the georeferenced frame of a real KITTI raw drive, crash/resume (fork-based
# kills of the fusion -> map pipeline on the synthetic street) and writes that fail (a full tmpfs,
# the file size limit) in the middle of that pipeline.
urbanmvs_add_test(map_test SOURCES tile_map_test.cc geodesy_test.cc map_pipeline.cc resume_test.cc
  disk_full_test.cc
  DEPS urbanmvs::map urbanmvs::fusion urbanmvs::sim urbanmvs::io yaml-cpp TIMEOUT 1800)
# The chunk format test reads the layer's private header.
target_include_directories(map_test PRIVATE ${PROJECT_SOURCE_DIR}/sdk/map/src)
