# Proves the installed package works for a downstream project: install this build into a temporary prefix,
# configure and build examples/ against it with find_package(urbanmvs), run the example.
add_test(NAME downstream_find_package
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DEXAMPLES_DIR=${PROJECT_SOURCE_DIR}/examples
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
    -DGENERATOR=${CMAKE_GENERATOR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/downstream.cmake)
set_tests_properties(downstream_find_package PROPERTIES TIMEOUT 1200)
