file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
if(NOT sources OR NOT TARGET kneesim_segmentation)
  return()
endif()
kneesim_add_test(NAME segmentation_tests SOURCES ${sources} LIBS kneesim_segmentation kneesim_test_support kneesim_geometry_testing)
# mr_model_test runs kneesim mr-model as a user does: the host and the plugins its model and passive tool need.
if(TARGET kneesim)
  add_dependencies(segmentation_tests kneesim kneesim_contact kneesim_ligaments kneesim_knee_mechanics)
  if(TARGET kneesim_muscles)  # lenhart2015.osim (the --into test) has Millard2012EquilibriumMuscle
    add_dependencies(segmentation_tests kneesim_muscles)
  endif()
  target_compile_definitions(segmentation_tests PRIVATE KNEESIM_BINARY="$<TARGET_FILE:kneesim>")
endif()
