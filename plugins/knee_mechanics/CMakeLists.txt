# Passive knee mechanics (on the quasi-static settler of tools/QuasiStaticSettler.h): the passive flexion / laxity tool and its HTML report (plots: io/SvgPlot).
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(kneesim_knee_mechanics SHARED ${sources})
target_link_libraries(kneesim_knee_mechanics PUBLIC kneesim_tools)
target_include_directories(kneesim_knee_mechanics PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
set_target_properties(kneesim_knee_mechanics PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${KNEESIM_PLUGIN_OUTPUT_DIR})
kneesim_warnings(kneesim_knee_mechanics)
