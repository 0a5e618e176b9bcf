# GPU support shared by the layers with CUDA backends: the device query (public, no CUDA types), and, at build
# time only, the internal headers: __host__ __device__ math (internal/urbanmvs/hd, compiled by g++ and nvcc alike)
# and the CUDA RAII helpers and the shared pool and streams (internal/urbanmvs/cuda). The CUDA runtime is linked statically so that binaries run
# on machines that only have the driver.
if(URBANMVS_HAVE_CUDA)
  urbanmvs_add_library(gpu SOURCES src/device_cuda.cu src/context_cuda.cu PUBLIC_DEPS urbanmvs::core CUDA::cudart_static)
  target_compile_definitions(urbanmvs_gpu PUBLIC URBANMVS_HAVE_CUDA=1)
else()
  urbanmvs_add_library(gpu SOURCES src/device_none.cc PUBLIC_DEPS urbanmvs::core)
endif()
target_include_directories(urbanmvs_gpu PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/internal>)
