# The `urbanmvs` executable: argument parsing and one file per subcommand (<name>_command.cc).
# The flag parser is a small library of its own: the benchmark programs parse their flags with it too.
add_library(urbanmvs_cli_args STATIC args.cc)
target_include_directories(urbanmvs_cli_args PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
urbanmvs_set_warnings(urbanmvs_cli_args)

add_executable(urbanmvs main.cc commands.cc
  info_command.cc
  eval_command.cc
  simulate_command.cc
  depth_command.cc
  seed_study_command.cc
  reconstruct_command.cc
  ablation_command.cc)
target_link_libraries(urbanmvs PRIVATE urbanmvs_cli_args urbanmvs::io urbanmvs::sim urbanmvs::eval
  urbanmvs::mvs)
target_link_libraries(urbanmvs PRIVATE urbanmvs::sensors urbanmvs::refine urbanmvs::fusion urbanmvs::map
  urbanmvs::export urbanmvs::gpu)
urbanmvs_set_warnings(urbanmvs)
install(TARGETS urbanmvs RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
