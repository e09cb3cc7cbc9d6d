# The contact backends: a factory that every build has (kneesim_contact_backend, plain C++), and the CUDA
# broadphase (kneesim_geometry_cuda), built whenever nvcc is found. CI has nvcc but no GPU: the CUDA code
# compiles there, and the GPU tests skip with a warning.
if(NOT TARGET kneesim_geometry)
  return()
endif()

# The device record layouts are plain C++ (host tests check them without CUDA): always built.
add_library(kneesim_gpu_layout STATIC GpuSurfaceLayout.cpp)
target_include_directories(kneesim_gpu_layout PUBLIC ${CMAKE_SOURCE_DIR}/components)
target_link_libraries(kneesim_gpu_layout PUBLIC kneesim_geometry)
kneesim_warnings(kneesim_gpu_layout)

include(CheckLanguage)
check_language(CUDA)
set(KNEESIM_HAVE_CUDA 0)
if(CMAKE_CUDA_COMPILER)
  # sm_90 machine code for the H100, plus compute_75 PTX that the driver compiles for any other GPU of
  # compute capability >= 7.5 (one device-code compile and one PTX generation: keeps CI's 2 cores busy briefly).
  if(NOT DEFINED CMAKE_CUDA_ARCHITECTURES)
    set(CMAKE_CUDA_ARCHITECTURES 90-real 75-virtual)
  endif()
  enable_language(CUDA)
  find_package(CUDAToolkit REQUIRED)
  set(KNEESIM_HAVE_CUDA 1)
  message(STATUS "KneeSim: CUDA broadphase enabled (nvcc ${CMAKE_CUDA_COMPILER_VERSION}, "
                 "architectures ${CMAKE_CUDA_ARCHITECTURES})")

  add_library(kneesim_geometry_cuda SHARED
    ContactKernel.cu
    ReduceKernels.cu
    CudaCheck.cpp
    DeviceBvhBuilder.cu
    DeviceMemory.cpp
    GpuContactEvaluator.cpp)
  set_target_properties(kneesim_geometry_cuda PROPERTIES
    CUDA_STANDARD 17
    CUDA_STANDARD_REQUIRED ON
    CUDA_RUNTIME_LIBRARY Static)
  target_include_directories(kneesim_geometry_cuda PUBLIC ${CMAKE_SOURCE_DIR}/components)
  target_link_libraries(kneesim_geometry_cuda PUBLIC kneesim_geometry PRIVATE kneesim_gpu_layout CUDA::cudart_static)
  # Device code: warnings are errors too; -lineinfo costs nothing at run time and lets ncu map to source.
  target_compile_options(kneesim_geometry_cuda PRIVATE
    $<$<COMPILE_LANGUAGE:CUDA>:--Werror=all-warnings -Xcompiler=-Wall,-Wextra -lineinfo>)
  # CUB's sort and reduce templates call constexpr host functions from device code (CCCL needs this flag).
  set_source_files_properties(DeviceBvhBuilder.cu PROPERTIES COMPILE_OPTIONS "--expt-relaxed-constexpr")
  kneesim_warnings(kneesim_geometry_cuda)
else()
  message(STATUS "KneeSim: nvcc not found; the CUDA broadphase is not built (broadphase gpu reports why)")
endif()

add_library(kneesim_contact_backend SHARED ContactBackend.cpp)
target_include_directories(kneesim_contact_backend PUBLIC ${CMAKE_SOURCE_DIR}/components)
target_link_libraries(kneesim_contact_backend PUBLIC kneesim_geometry)
target_compile_definitions(kneesim_contact_backend PRIVATE KNEESIM_HAVE_CUDA=${KNEESIM_HAVE_CUDA})
if(KNEESIM_HAVE_CUDA)
  target_link_libraries(kneesim_contact_backend PUBLIC kneesim_geometry_cuda)
endif()
kneesim_warnings(kneesim_contact_backend)

# GPU tests (sources in tests/geometry_gpu/). They pass without a GPU: each GPU test WARNs and returns.
if(KNEESIM_BUILD_TESTS)
  include(KneeSimTest)
  if(NOT DEFINED KNEESIM_SHARED_DATA)
    get_filename_component(KNEESIM_SHARED_DATA "${CMAKE_SOURCE_DIR}/../shared/data" ABSOLUTE)
  endif()
  set(_gpu_test_dir ${CMAKE_SOURCE_DIR}/tests/geometry_gpu)
  set(_gpu_tests ${_gpu_test_dir}/gpu_backend_test.cpp)
  if(KNEESIM_HAVE_CUDA)
    list(APPEND _gpu_tests ${_gpu_test_dir}/gpu_contact_test.cpp)
  endif()
  kneesim_add_test(NAME geometry_gpu_tests SOURCES ${_gpu_tests}
                   LIBS kneesim_contact_backend kneesim_gpu_layout kneesim_geometry_testing kneesim_geometry
                        kneesim_allocation_counter)
  target_compile_definitions(geometry_gpu_tests PRIVATE KNEESIM_HAVE_CUDA=${KNEESIM_HAVE_CUDA})
endif()
