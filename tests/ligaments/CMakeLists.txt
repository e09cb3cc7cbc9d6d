kneesim_add_test(NAME ligaments_tests
  SOURCES blankevoort_law_test.cpp ligament_bundle_test.cpp real_ligaments_test.cpp
  LIBS kneesim_test_support kneesim_ligaments)
