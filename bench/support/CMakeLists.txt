# What the contact benchmarks share (BenchSupport.h): rows, the JSON writer, the knee-like case.
if(TARGET kneesim_geometry)
  add_library(kneesim_bench_support STATIC BenchSupport.cpp)
  target_include_directories(kneesim_bench_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(kneesim_bench_support PUBLIC kneesim_geometry_testing kneesim_geometry)
  kneesim_warnings(kneesim_bench_support)
endif()
