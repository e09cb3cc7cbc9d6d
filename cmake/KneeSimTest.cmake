# kneesim_add_test(NAME area_thing SOURCES a.cpp b.cpp LIBS lib1 lib2)
# One Catch2 executable per area; every TEST_CASE becomes a CTest test.
# A test that prints tests/support/RealData.h's SKIPPED line (real data absent, KNEESIM_SKIP_REAL_DATA=1) counts
# as skipped, not passed: ctest's summary lists it under "did not run" with "(Skipped)".
function(kneesim_add_test)
  cmake_parse_arguments(T "" "NAME" "SOURCES;LIBS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE kneesim_test_main ${T_LIBS})
  target_include_directories(${T_NAME} PRIVATE ${CMAKE_SOURCE_DIR}/tests/support)
  target_compile_definitions(${T_NAME} PRIVATE
    KNEESIM_SHARED_DATA="${KNEESIM_SHARED_DATA}"
    KNEESIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    KNEESIM_PLUGIN_DIR="${KNEESIM_PLUGIN_OUTPUT_DIR}")
  kneesim_warnings(${T_NAME})
  catch_discover_tests(${T_NAME} TEST_PREFIX "${T_NAME}:" PROPERTIES TIMEOUT 600
                       SKIP_REGULAR_EXPRESSION "SKIPPED [(]KNEESIM_SKIP_REAL_DATA=1[)]: ")
endfunction()
