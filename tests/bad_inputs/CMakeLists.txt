kneesim_add_test(NAME bad_inputs_tests SOURCES bad_inputs_test.cpp BadInputCase.cpp kill_safety_test.cpp muscle_bad_inputs_test.cpp cmc_bad_inputs_test.cpp batch_bad_inputs_test.cpp dm_gait_cmc_script_test.cpp
  LIBS kneesim_test_support kneesim_knee_generator)
add_dependencies(bad_inputs_tests kneesim kneesim_contact kneesim_ligaments kneesim_knee_mechanics kneesim_muscles)
target_compile_definitions(bad_inputs_tests PRIVATE KNEESIM_BINARY="$<TARGET_FILE:kneesim>")
# The segmentation's rows where kneesim is built with it (KNEESIM_WITH_IMAGING).
if(TARGET kneesim_segmentation)
  target_sources(bad_inputs_tests PRIVATE segmentation_bad_inputs_test.cpp)
endif()
# Bad images (DICOM series, formats, orientation) for `kneesim segment --pick`, written by the test with ITK.
if(TARGET kneesim_imaging_testing)
  target_sources(bad_inputs_tests PRIVATE image_bad_inputs_test.cpp)
  target_link_libraries(bad_inputs_tests PRIVATE kneesim_imaging_testing)
endif()
