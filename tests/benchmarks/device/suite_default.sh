# The first GPU suite: backend agreement, then the full schedule and its variants on KITTI 04 (51 frames).
run cuda_test 240 $B mvs_cuda_test
run full 300 $B patch_match_benchmark --backend cuda --quiet --json "$OUT/json/full.json"
run acmp_single_scale 200 $B patch_match_benchmark --backend cuda --quiet --scales 1 --no-gc --json "$OUT/json/single.json"
run ms_no_gc 200 $B patch_match_benchmark --backend cuda --quiet --no-gc --json "$OUT/json/ms_nogc.json"
run full_1stream 200 $B patch_match_benchmark --backend cuda --quiet --streams 1 --frames 0:10 --json "$OUT/json/full_1stream.json"
