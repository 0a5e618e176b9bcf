# Benchmarks: programs, not tests. Each prints a table and writes JSON (--json PATH); results are recorded in
# docs/BENCHMARKS.md with the card, the input and the date. Not registered with ctest.
function(urbanmvs_add_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS})
  urbanmvs_set_warnings(${name})
endfunction()

urbanmvs_add_benchmark(patch_match_benchmark SOURCES patch_match_benchmark.cc
  DEPS urbanmvs::mvs urbanmvs::refine urbanmvs::io urbanmvs::eval urbanmvs::gpu urbanmvs_cli_args)
if(TARGET urbanmvs_export)
  urbanmvs_add_benchmark(fusion_map_benchmark SOURCES fusion_map_benchmark.cc
    DEPS urbanmvs::fusion urbanmvs::map urbanmvs::export urbanmvs::sim urbanmvs_cli_args)
endif()
urbanmvs_add_benchmark(refine_benchmark SOURCES refine_benchmark.cc
  DEPS urbanmvs::refine urbanmvs::sim urbanmvs::gpu urbanmvs::io urbanmvs_cli_args)
if(TARGET urbanmvs-mpi)
  urbanmvs_add_benchmark(scaling_benchmark SOURCES scaling_benchmark.cc DEPS urbanmvs::core urbanmvs_cli_args)
  target_compile_definitions(scaling_benchmark PRIVATE URBANMVS_MPIEXEC="${MPIEXEC_EXECUTABLE}"
    URBANMVS_MPI_BIN="$<TARGET_FILE:urbanmvs-mpi>")
  add_dependencies(scaling_benchmark urbanmvs-mpi)
endif()
urbanmvs_add_benchmark(seed_fallback_benchmark SOURCES seed_fallback_benchmark.cc
  DEPS urbanmvs::sensors urbanmvs::studies urbanmvs::mvs urbanmvs::refine urbanmvs::io urbanmvs::eval urbanmvs::gpu
    urbanmvs_cli_args)
urbanmvs_add_benchmark(seed_fill_benchmark SOURCES seed_fill_benchmark.cc
  DEPS urbanmvs::sensors urbanmvs::studies urbanmvs::io urbanmvs::eval urbanmvs_cli_args)
