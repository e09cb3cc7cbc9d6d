# Muscle evaluation and forward-step costs with gait2354's 54 Thelen2003Muscles (needs Simbody).
add_executable(muscle_bench muscle_bench.cpp)
target_link_libraries(muscle_bench PRIVATE kneesim_tools kneesim_muscles)
target_compile_definitions(muscle_bench PRIVATE
  KNEESIM_SHARED_DATA="${KNEESIM_SHARED_DATA_DIR}" KNEESIM_PLUGIN_DIR="${KNEESIM_PLUGIN_OUTPUT_DIR}")
add_dependencies(muscle_bench kneesim_opensim_basics kneesim_ligaments kneesim_muscles)
kneesim_warnings(muscle_bench)
