# The `urbanmvs` executable: argument parsing and one file per subcommand (<name>_command.cc).
add_executable(urbanmvs main.cc args.cc commands.cc
  info_command.cc
  eval_command.cc
  simulate_command.cc)
target_link_libraries(urbanmvs PRIVATE urbanmvs::io urbanmvs::sim urbanmvs::eval)
urbanmvs_set_warnings(urbanmvs)
install(TARGETS urbanmvs RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
