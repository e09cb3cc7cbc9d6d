# A plugin built only for the tests, loaded at run time like a third party's.
add_library(kneesim_test_plugin MODULE test_plugin/ConstantGeneralizedForcePlugin.cpp)
target_link_libraries(kneesim_test_plugin PRIVATE kneesim_model)
set_target_properties(kneesim_test_plugin PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/test_plugins)
kneesim_warnings(kneesim_test_plugin)

kneesim_add_test(NAME framework_tests
  SOURCES reader_diagnostics_test.cpp model_defaults_test.cpp registry_test.cpp plugin_loading_test.cpp enum_property_test.cpp xml_component_writer_test.cpp
    real_data_test.cpp worker_pool_test.cpp
  LIBS kneesim_test_support)
# The writer's round trips read the real models with the ligament and contact plugins.
add_dependencies(framework_tests kneesim_test_plugin kneesim_ligaments kneesim_contact)
target_compile_definitions(framework_tests PRIVATE KNEESIM_TEST_PLUGIN="$<TARGET_FILE:kneesim_test_plugin>")
