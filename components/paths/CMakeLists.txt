# Paths through points on bodies that wrap over surfaces: GeometryPath, its path points and
# wraps, the wrap surfaces and the shortest-path geometry over them. Linked by the force
# plugins that pull along a path (ligaments now, muscles next) and by opensim_basics, which
# registers the wrap surfaces.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(kneesim_paths SHARED ${sources})
target_link_libraries(kneesim_paths PUBLIC kneesim_model)
kneesim_warnings(kneesim_paths)
