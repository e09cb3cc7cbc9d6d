# Tools that drive a model: loading with diagnostics, forward simulation, IK, ID, CMC (with its initial settle on the
# quasi-static settler); and the cartilage grown on a bone patch (the geometry core).
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(kneesim_tools SHARED ${sources})
target_link_libraries(kneesim_tools PUBLIC kneesim_model kneesim_simulation kneesim_geometry kneesim_io)
kneesim_warnings(kneesim_tools)
