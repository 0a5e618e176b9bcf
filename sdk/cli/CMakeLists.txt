# The `urbanmvs` executable: argument parsing and one file per subcommand (<name>_command.cc), listed in the
# command table of commands.cc. The flag parser is a small library of its own: the benchmark programs parse
# their flags with it too.
add_library(urbanmvs_cli_args STATIC args.cc)
target_include_directories(urbanmvs_cli_args PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
urbanmvs_set_warnings(urbanmvs_cli_args)

# Commands that need no PCL.
add_library(urbanmvs_cli_commands OBJECT
  info_command.cc
  eval_command.cc
  simulate_command.cc
  depth_command.cc
  seed_study_command.cc
  ablation_command.cc)
target_link_libraries(urbanmvs_cli_commands PUBLIC urbanmvs_cli_args urbanmvs::io urbanmvs::sim
  urbanmvs::eval urbanmvs::mvs urbanmvs::sensors urbanmvs::studies urbanmvs::refine urbanmvs::fusion urbanmvs::map
  urbanmvs::pipeline urbanmvs::gpu)
urbanmvs_set_warnings(urbanmvs_cli_commands)

# The flags and config of a reconstruct run (reconstruct_setup.h), shared by `reconstruct` and urbanmvs-mpi.
add_library(urbanmvs_cli_setup STATIC reconstruct_setup.cc)
target_include_directories(urbanmvs_cli_setup PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
  ${PROJECT_SOURCE_DIR}/sdk/export/include)  # ExportOptions only (header-only)
target_link_libraries(urbanmvs_cli_setup PUBLIC urbanmvs_cli_args urbanmvs::pipeline urbanmvs::sim)
urbanmvs_set_warnings(urbanmvs_cli_setup)

# urbanmvs: every command; `reconstruct` exports PCD tiles (PCL) and `export` exports an existing map.
add_executable(urbanmvs main.cc commands.cc reconstruct_command.cc export_command.cc)
target_compile_definitions(urbanmvs PRIVATE URBANMVS_CLI_WITH_EXPORT=1)
target_link_libraries(urbanmvs PRIVATE urbanmvs_cli_commands urbanmvs_cli_setup urbanmvs::export)
urbanmvs_set_warnings(urbanmvs)
# `calib` (LiDAR-camera extrinsic, Ceres) only in urbanmvs: urbanmvs-gpu and the commands library
# stay free of Ceres. calib/ is added after sdk/, so the target is linked by name.
if(EXISTS ${PROJECT_SOURCE_DIR}/calib/CMakeLists.txt)
  target_sources(urbanmvs PRIVATE calib_command.cc)
  target_compile_definitions(urbanmvs PRIVATE URBANMVS_CLI_WITH_CALIB=1)
  target_link_libraries(urbanmvs PRIVATE urbanmvs_calib)
endif()
# `view` (the web viewer, cpp-httplib) only in urbanmvs, when sdk/viewer was built.
if(TARGET urbanmvs_viewer)
  target_sources(urbanmvs PRIVATE view_command.cc)
  target_compile_definitions(urbanmvs PRIVATE URBANMVS_CLI_WITH_VIEW=1)
  target_link_libraries(urbanmvs PRIVATE urbanmvs::viewer)
endif()
install(TARGETS urbanmvs RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# urbanmvs-gpu: the same commands without PCL (whose VTK closure is ~90 MB), small enough to copy to GPU
# machines; its `reconstruct` writes the tile map and leaves the export to `urbanmvs export`.
add_executable(urbanmvs-gpu main.cc commands.cc reconstruct_command.cc)
target_link_libraries(urbanmvs-gpu PRIVATE urbanmvs_cli_commands urbanmvs_cli_setup)
urbanmvs_set_warnings(urbanmvs-gpu)
install(TARGETS urbanmvs-gpu RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
