kneesim_add_test(NAME batch_tests SOURCES batch_plan_test.cpp batch_run_test.cpp batch_sequence_test.cpp thickness_gait_batch_test.cpp LIBS kneesim_test_support kneesim_batch)
add_dependencies(batch_tests kneesim)
target_compile_definitions(batch_tests PRIVATE KNEESIM_BINARY="$<TARGET_FILE:kneesim>")
