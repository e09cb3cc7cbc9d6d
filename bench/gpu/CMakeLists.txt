# The GPU broadphase benchmark (needs the CUDA backend; built only where nvcc was found).
# Hooked in by bench/CMakeLists.txt: add_subdirectory(gpu).
if(TARGET kneesim_geometry_cuda)
  find_package(CUDAToolkit REQUIRED)
  add_executable(gpu_contact_bench gpu_contact_bench.cpp)
  target_link_libraries(gpu_contact_bench PRIVATE kneesim_bench_support kneesim_geometry_cuda kneesim_geometry CUDA::cudart_static)
  kneesim_warnings(gpu_contact_bench)
endif()
