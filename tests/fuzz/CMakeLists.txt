# libFuzzer targets, one per family of readers of outside data, each named for what it reads and fed
# through the library's public reading functions (docs/FUZZING.md). Built with
# -DURBANMVS_BUILD_FUZZERS=ON (clang, ASan + UBSan). Each target's seed corpus is corpus/<target>/;
# the ctest `<target>_corpus` (label fuzz) replays it, .ci/sanitize also fuzzes each for a while.

# urbanmvs_add_fuzzer(<name> DEPS ...): <name>.cc with the shared input helpers.
function(urbanmvs_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  add_executable(${name} ${name}.cc fuzz_input.cc)
  target_link_libraries(${name} PRIVATE ${ARG_DEPS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  urbanmvs_set_warnings(${name})
  add_test(NAME ${name}_corpus
    COMMAND ${name} -runs=0 -timeout=30 ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  set_tests_properties(${name}_corpus PROPERTIES LABELS fuzz TIMEOUT 300)
endfunction()

urbanmvs_add_fuzzer(kitti_calib_fuzzer DEPS urbanmvs::io urbanmvs::calib)
urbanmvs_add_fuzzer(kitti_raw_calib_fuzzer DEPS urbanmvs::io urbanmvs::calib)
urbanmvs_add_fuzzer(kitti_poses_fuzzer DEPS urbanmvs::io)
urbanmvs_add_fuzzer(kitti_times_fuzzer DEPS urbanmvs::io)
urbanmvs_add_fuzzer(kitti_velodyne_fuzzer DEPS urbanmvs::io)
urbanmvs_add_fuzzer(oxts_fuzzer DEPS urbanmvs::io)
urbanmvs_add_fuzzer(colmap_text_fuzzer DEPS urbanmvs::io)
urbanmvs_add_fuzzer(colmap_binary_fuzzer DEPS urbanmvs::io)
urbanmvs_add_fuzzer(ply_fuzzer DEPS urbanmvs::io)
urbanmvs_add_fuzzer(image_fuzzer DEPS urbanmvs::io)
urbanmvs_add_fuzzer(depth_map_fuzzer DEPS urbanmvs::io)
urbanmvs_add_fuzzer(config_fuzzer DEPS urbanmvs::io urbanmvs::map urbanmvs::fusion urbanmvs::calib)
# The CLI's list of config sections (headers of the CLI and of the pipeline, nothing to link).
target_include_directories(config_fuzzer PRIVATE ${PROJECT_SOURCE_DIR}/sdk/cli
  ${PROJECT_SOURCE_DIR}/sdk/pipeline/include)
urbanmvs_add_fuzzer(map_manifest_fuzzer DEPS urbanmvs::map)
find_package(ZLIB REQUIRED)
urbanmvs_add_fuzzer(tile_chunk_fuzzer DEPS urbanmvs::map ZLIB::ZLIB)
urbanmvs_add_fuzzer(rig_yaml_fuzzer DEPS urbanmvs::calib)
