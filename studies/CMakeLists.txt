# Studies on top of the stages: the seed study (PatchMatch against the number and quality of seeds, each run next
# to its seeds alone) and the paper's ablation. The seed study's plot draws with OpenCV, which sensors links
# (shared, or its static archives with URBANMVS_STATIC_DEPS); only its headers are needed here.
urbanmvs_add_library(studies
  SOURCES src/ablation.cc src/seed_study.cc src/study_plot.cc
  PUBLIC_DEPS urbanmvs::core urbanmvs::eval urbanmvs::mvs urbanmvs::refine urbanmvs::sensors
  PRIVATE_DEPS urbanmvs::io)
target_include_directories(urbanmvs_studies SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
