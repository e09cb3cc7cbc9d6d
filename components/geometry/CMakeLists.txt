# The contact geometry core: meshes, BVH, ray queries, elastic-foundation evaluation.
# Eigen and the standard library only, so it builds anywhere (also on the GPU machine).
file(GLOB KNEESIM_GEOMETRY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(NOT KNEESIM_GEOMETRY_SOURCES)
  return()
endif()
add_library(kneesim_geometry SHARED ${KNEESIM_GEOMETRY_SOURCES})
target_include_directories(kneesim_geometry PUBLIC ${CMAKE_SOURCE_DIR}/components)
target_link_libraries(kneesim_geometry PUBLIC Eigen3::Eigen Threads::Threads kneesim_io)
find_package(ZLIB)
if(ZLIB_FOUND)
  target_link_libraries(kneesim_geometry PRIVATE ZLIB::ZLIB)
  target_compile_definitions(kneesim_geometry PRIVATE KNEESIM_HAVE_ZLIB=1)
endif()
kneesim_warnings(kneesim_geometry)

# The CUDA broadphase, built whenever nvcc is found (CI has nvcc but no GPU).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cuda/CMakeLists.txt)
  add_subdirectory(cuda)
endif()

# The watertight triangle test must round identically in its scalar and vector forms (BatchKernels.h): no fused
# multiply-adds in either, whatever -march a build adds.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/RayQuery.cpp ${CMAKE_CURRENT_SOURCE_DIR}/BatchKernels.cpp
                            PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
# Its vector kernels pass vectors only to inlined lambdas, whose ABI does not matter.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/BatchKernels.cpp PROPERTIES COMPILE_OPTIONS
                            "-ffp-contract=off;-Wno-psabi")
