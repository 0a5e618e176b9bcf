# The tile map: voxel-downsampled tiles with a memory budget, the crash-safe voxel chunk store and
# manifest (resumable runs), the merge of map folders of disjoint tiles, geodesy (lat/lon <-> UTM) and Autoware's map description files.
# zlib's CRC-32 for the chunk, tile and state checksums (the static archive where io links the codecs statically).
set(map_zlib ZLIB::ZLIB)
if(URBANMVS_STATIC_DEPS AND URBANMVS_ZLIB_STATIC)
  set(map_zlib ${URBANMVS_ZLIB_STATIC})
endif()
urbanmvs_add_library(map
  SOURCES src/atomic_file.cc src/crc32.cc src/disk_space.cc src/geodesy.cc src/manifest.cc src/map_frame.cc
          src/map_merge.cc src/map_metadata.cc src/map_reader.cc src/tile_map.cc src/tile_map_options.cc
          src/tile_store.cc src/voxel_chunk.cc src/voxel_table.cc
  PUBLIC_DEPS urbanmvs::core
  PRIVATE_DEPS ${map_zlib})
target_include_directories(urbanmvs_map SYSTEM PRIVATE $<TARGET_PROPERTY:ZLIB::ZLIB,INTERFACE_INCLUDE_DIRECTORIES>)
