# Muscle evaluation costs (needs Simbody and the muscles plugin; not built with KNEESIM_GEOMETRY_ONLY).
add_executable(millard_bench millard_bench.cpp)
target_link_libraries(millard_bench PRIVATE kneesim_tools kneesim_muscles)
target_compile_definitions(millard_bench PRIVATE
  KNEESIM_SHARED_DATA="${KNEESIM_SHARED_DATA_DIR}" KNEESIM_PLUGIN_DIR="${KNEESIM_PLUGIN_OUTPUT_DIR}")
add_dependencies(millard_bench kneesim_opensim_basics kneesim_ligaments kneesim_muscles)
kneesim_warnings(millard_bench)
