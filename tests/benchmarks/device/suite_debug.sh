# Memory checking of the CUDA backend, the backend tests, and the full schedule with the default kernels.
SAN=$(command -v compute-sanitizer || ls /usr/local/cuda*/bin/compute-sanitizer 2>/dev/null | head -1)
P="$B patch_match_benchmark --backend cuda --quiet"
run memcheck4 400 env LD_LIBRARY_PATH=$PWD/.bundle/lib "$SAN" --tool memcheck --show-backtrace device --print-limit 20 ./.bundle/bin/patch_match_benchmark --backend cuda --quiet --frames 0:7
run cuda_test 240 $B mvs_cuda_test
run full 120 $P --json "$OUT/json/full.json"
run full_seed1 120 $P --set random_seed=1 --json "$OUT/json/full_seed1.json"
run tau5 120 $P --set tau=5 --json "$OUT/json/tau5.json"
run tau5_lrep02 120 $P --set tau=5,lambda_rep=0.2 --json "$OUT/json/tau5_lrep02.json"
run streams1 200 $P --streams 1 --json "$OUT/json/streams1.json"
