# Tools that drive a model: loading with diagnostics, forward simulation, inverse dynamics.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(kneesim_tools SHARED ${sources})
target_link_libraries(kneesim_tools PUBLIC kneesim_model kneesim_simulation kneesim_io kneesim_geometry)
kneesim_warnings(kneesim_tools)
