# Benchmarks: each prints a table and can write JSON (--json FILE). See bench/README.md.
# contact/ (and gpu/, where the CUDA backend is built) need only the Eigen-only geometry core, so this folder
# builds with -DKNEESIM_GEOMETRY_ONLY=ON; model/ and simulation/ need Simbody.
if(TARGET kneesim_geometry AND NOT TARGET kneesim_geometry_testing)
  add_subdirectory(${CMAKE_SOURCE_DIR}/tests/support/geometry ${CMAKE_BINARY_DIR}/bench/geometry_testing)
endif()
add_subdirectory(support)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/contact/CMakeLists.txt)
  add_subdirectory(contact)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/gpu/CMakeLists.txt)
  add_subdirectory(gpu)
endif()
if(NOT KNEESIM_GEOMETRY_ONLY AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/model/CMakeLists.txt)
  add_subdirectory(model)
endif()
if(NOT KNEESIM_GEOMETRY_ONLY AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/simulation/CMakeLists.txt)
  add_subdirectory(simulation)
endif()
