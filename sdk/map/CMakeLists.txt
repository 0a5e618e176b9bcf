# The tile map: voxel-downsampled tiles with a memory budget, the crash-safe voxel chunk store and
# manifest (resumable runs), the merge of map folders of disjoint tiles, geodesy (lat/lon <-> UTM) and Autoware's map description files.
urbanmvs_add_library(map
  SOURCES src/atomic_file.cc src/crc32.cc src/disk_space.cc src/geodesy.cc src/manifest.cc src/map_frame.cc
          src/map_merge.cc src/map_metadata.cc src/map_reader.cc src/tile_map.cc src/tile_map_options.cc
          src/tile_store.cc src/voxel_chunk.cc src/voxel_table.cc
  PUBLIC_DEPS urbanmvs::core)
