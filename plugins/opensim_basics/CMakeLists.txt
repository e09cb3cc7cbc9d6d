# OpenSim's joints, functions, constraints, basic forces, external loads and wrap surfaces.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(kneesim_opensim_basics SHARED ${sources})
target_link_libraries(kneesim_opensim_basics PUBLIC kneesim_model kneesim_paths kneesim_io)
target_include_directories(kneesim_opensim_basics PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
set_target_properties(kneesim_opensim_basics PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${KNEESIM_PLUGIN_OUTPUT_DIR})
kneesim_warnings(kneesim_opensim_basics)
