# Muscles along the shared paths of components/paths, on the curve mathematics of components/muscles.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(kneesim_muscles SHARED ${sources})
target_link_libraries(kneesim_muscles PUBLIC kneesim_model kneesim_paths kneesim_muscle_curves)
target_include_directories(kneesim_muscles PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
set_target_properties(kneesim_muscles PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${KNEESIM_PLUGIN_OUTPUT_DIR})
kneesim_warnings(kneesim_muscles)
