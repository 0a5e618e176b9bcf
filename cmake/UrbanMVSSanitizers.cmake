# Sanitizer and fuzzing builds (.ci/sanitize, docs/FUZZING.md). Both instrument every target of the
# build, so that the libraries a test or fuzz target calls are checked too, not only its own code.
#
#   URBANMVS_SANITIZE=address,undefined   any -fsanitize= list (clang or gcc); UBSan findings abort,
#                                         so a test or fuzz target fails on them
#   URBANMVS_BUILD_FUZZERS=ON             clang only: libFuzzer coverage for every target and the
#                                         fuzz targets of tests/fuzz (address,undefined by default)

if(URBANMVS_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "URBANMVS_BUILD_FUZZERS needs clang (libFuzzer), e.g. -DCMAKE_CXX_COMPILER=clang++")
  endif()
  if(URBANMVS_SANITIZE STREQUAL "")
    set(URBANMVS_SANITIZE address,undefined)
  endif()
  # Coverage for the fuzzer in every object; only the fuzz targets link libFuzzer's main.
  add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-fsanitize=fuzzer-no-link>)
endif()

if(NOT URBANMVS_SANITIZE STREQUAL "")
  if(URBANMVS_HAVE_CUDA)
    message(FATAL_ERROR "URBANMVS_SANITIZE needs URBANMVS_WITH_CUDA=OFF (nvcc objects are not instrumented)")
  endif()
  message(STATUS "UrbanMVS: sanitizers ${URBANMVS_SANITIZE}")
  add_compile_options(
    $<$<COMPILE_LANGUAGE:CXX>:-fsanitize=${URBANMVS_SANITIZE}>
    $<$<COMPILE_LANGUAGE:CXX>:-fno-sanitize-recover=all>
    $<$<COMPILE_LANGUAGE:CXX>:-fno-omit-frame-pointer>)
  add_link_options(-fsanitize=${URBANMVS_SANITIZE})
endif()
