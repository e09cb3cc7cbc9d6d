kneesim_add_test(NAME host_tests SOURCES kneesim_cli_test.cpp LIBS kneesim_test_support)
add_dependencies(host_tests kneesim kneesim_ligaments kneesim_muscles)
target_compile_definitions(host_tests PRIVATE KNEESIM_BINARY="$<TARGET_FILE:kneesim>")
