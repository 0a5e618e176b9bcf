# Examples: small programs that use UrbanMVS the way an application does, through the installed package.
# Built inside the main tree (targets already exist) and, by tests/downstream, as a separate project against
# an installed copy: cmake -S examples -B build-examples -DCMAKE_PREFIX_PATH=<install prefix>.
cmake_minimum_required(VERSION 3.24)
if(NOT TARGET urbanmvs::mvs)
  project(urbanmvs_examples LANGUAGES CXX)
  find_package(urbanmvs 0.1 REQUIRED)
endif()

add_executable(street_depth street_depth.cc)
target_link_libraries(street_depth PRIVATE urbanmvs::mvs urbanmvs::sim urbanmvs::eval)
