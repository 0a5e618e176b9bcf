# Map export: PCD read back through PCL, LAS through a reader written in the test, PLY through io.
if(URBANMVS_BUILD_EXPORT)
  urbanmvs_add_test(export_test
    SOURCES export_test.cc export_command_test.cc ${PROJECT_SOURCE_DIR}/sdk/cli/export_command.cc
    DEPS urbanmvs::export urbanmvs::map urbanmvs::io urbanmvs_cli_args yaml-cpp)
  # PCL's reader, linked like the export layer links its writer (see sdk/export/CMakeLists.txt).
  foreach(pcl_target ${PCL_IO_LIBRARIES} ${PCL_COMMON_LIBRARIES})
    target_link_libraries(export_test PRIVATE $<TARGET_LINKER_FILE:${pcl_target}>)
  endforeach()
  target_include_directories(export_test SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
  # The config's section list (header-only) that export_command.cc checks against.
  target_include_directories(export_test PRIVATE ${PROJECT_SOURCE_DIR}/sdk/pipeline/include)
  target_compile_definitions(export_test PRIVATE ${PCL_DEFINITIONS})
endif()
