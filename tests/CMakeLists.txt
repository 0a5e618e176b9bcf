find_package(GTest REQUIRED)

add_library(urbanmvs_test_support STATIC support/test_data.cc support/run_command.cc)
target_include_directories(urbanmvs_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(urbanmvs_test_support PUBLIC GTest::gtest)
target_compile_definitions(urbanmvs_test_support PRIVATE URBANMVS_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# One folder per layer, mirroring sdk/, sensors/ and calib/.
foreach(dir core io sim eval mvs refine fusion map export pipeline viewer cli distributed sensors calib studies downstream benchmarks)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
