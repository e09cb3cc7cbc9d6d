# Ligament bundles (LigamentBundle) along the shared paths of components/paths.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(kneesim_ligaments SHARED ${sources})
target_link_libraries(kneesim_ligaments PUBLIC kneesim_model kneesim_paths)
target_include_directories(kneesim_ligaments PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
set_target_properties(kneesim_ligaments PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${KNEESIM_PLUGIN_OUTPUT_DIR})
kneesim_warnings(kneesim_ligaments)
