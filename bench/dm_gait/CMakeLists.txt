# DM forward dynamics, the base cost of the knee's co-simulation (issue 17, Measure): steps, wall time and its
# split into contact, ligaments, muscles and integration, with CVODE and RungeKuttaMerson (needs Simbody).
add_executable(dm_gait_bench dm_gait_bench.cpp)
target_link_libraries(dm_gait_bench PRIVATE kneesim_bench_support kneesim_tools)
target_compile_definitions(dm_gait_bench PRIVATE
  KNEESIM_SHARED_DATA="${KNEESIM_SHARED_DATA_DIR}" KNEESIM_PLUGIN_DIR="${KNEESIM_PLUGIN_OUTPUT_DIR}")
add_dependencies(dm_gait_bench kneesim_opensim_basics kneesim_contact kneesim_ligaments kneesim_muscles)
kneesim_warnings(dm_gait_bench)
