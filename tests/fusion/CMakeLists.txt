# Fusion: analytic scenes with exact counts, and the synthetic street (ground truth with noise, and
# a CPU PatchMatch run) scored against the analytic surfaces.
urbanmvs_add_test(fusion_test SOURCES fusion_test.cc fusion_street_test.cc
  DEPS urbanmvs::fusion urbanmvs::mvs urbanmvs::sim TIMEOUT 1800)
