# Model loading and forward-step costs (needs Simbody; not built with KNEESIM_GEOMETRY_ONLY).
add_executable(model_bench model_bench.cpp)
target_link_libraries(model_bench PRIVATE kneesim_tools kneesim_geometry)
target_compile_definitions(model_bench PRIVATE
  KNEESIM_SHARED_DATA="${KNEESIM_SHARED_DATA_DIR}" KNEESIM_PLUGIN_DIR="${KNEESIM_PLUGIN_OUTPUT_DIR}")
add_dependencies(model_bench kneesim_opensim_basics)
kneesim_warnings(model_bench)

# Inverse kinematics frames per second (gait2354 subject01; --all adds lenhart2015 and DM).
add_executable(ik_bench ik_bench.cpp)
target_link_libraries(ik_bench PRIVATE kneesim_tools)
target_compile_definitions(ik_bench PRIVATE
  KNEESIM_SHARED_DATA="${KNEESIM_SHARED_DATA_DIR}" KNEESIM_PLUGIN_DIR="${KNEESIM_PLUGIN_OUTPUT_DIR}" KNEESIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(ik_bench kneesim_opensim_basics kneesim_ligaments kneesim_muscles)
kneesim_warnings(ik_bench)
