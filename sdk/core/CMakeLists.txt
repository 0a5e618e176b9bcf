urbanmvs_add_library(core
  SOURCES src/camera.cc src/delaunay.cc src/image.cc src/log.cc src/maps.cc src/parallel.cc src/pose.cc
          src/memory_usage.cc src/progress.cc src/sequence.cc src/frame_sources.cc src/timeline.cc
  PUBLIC_DEPS Eigen3::Eigen Threads::Threads
  PRIVATE_DEPS CGAL::CGAL)
