# Test and benchmark support of the geometry core, not part of the shipped library: the deterministic mesh
# generators, the generated knee-like contact surfaces, and the BVH layouts kept only for comparison with the
# binary tree. Headers are included as "geometry/<Name>.h" (the include folder is tests/support).
# Added by tests/CMakeLists.txt, or by bench/CMakeLists.txt when the tests are not built.
add_library(kneesim_geometry_testing STATIC MeshGenerators.cpp ContactTestSurfaces.cpp BvhComparisonLayouts.cpp)
target_include_directories(kneesim_geometry_testing PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(kneesim_geometry_testing PUBLIC kneesim_geometry)
kneesim_warnings(kneesim_geometry_testing)
