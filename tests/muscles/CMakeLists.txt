# The curve mathematics (kneesim_muscle_curves) and the muscle components of the muscles plugin: every
# *_test.cpp here is one binary, muscles_tests.
file(GLOB KNEESIM_MUSCLES_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
if(NOT KNEESIM_MUSCLES_TEST_SOURCES OR NOT TARGET kneesim_muscle_curves)
  return()
endif()
kneesim_add_test(NAME muscles_tests SOURCES ${KNEESIM_MUSCLES_TEST_SOURCES}
  LIBS kneesim_muscle_curves kneesim_test_support kneesim_muscles kneesim_ligaments)
add_dependencies(muscles_tests kneesim_ligaments kneesim_muscles)
