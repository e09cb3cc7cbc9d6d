kneesim_add_test(NAME paths_tests SOURCES wrap_geometry_test.cpp LIBS kneesim_paths)
