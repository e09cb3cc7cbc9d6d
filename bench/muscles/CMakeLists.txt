# Muscle costs (need Simbody and the muscles plugin; not built with KNEESIM_GEOMETRY_ONLY):
#   muscle_bench   evaluation and forward-step costs with gait2354's 54 Thelen2003Muscles;
#   millard_bench  evaluation of the Millard2012EquilibriumMuscles of lenhart2015 and DM.
foreach(bench muscle_bench millard_bench)
  add_executable(${bench} ${bench}.cpp)
  target_link_libraries(${bench} PRIVATE kneesim_tools kneesim_muscles)
  target_compile_definitions(${bench} PRIVATE
    KNEESIM_SHARED_DATA="${KNEESIM_SHARED_DATA_DIR}" KNEESIM_PLUGIN_DIR="${KNEESIM_PLUGIN_OUTPUT_DIR}")
  add_dependencies(${bench} kneesim_opensim_basics kneesim_ligaments kneesim_muscles)
  kneesim_warnings(${bench})
endforeach()
