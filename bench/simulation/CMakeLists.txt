# Integrator costs on the simulation tests' pendulum models (Simbody and kneesim_simulation only).
add_executable(integrator_bench integrator_bench.cpp ${CMAKE_SOURCE_DIR}/tests/simulation/PendulumModels.cpp)
target_include_directories(integrator_bench PRIVATE ${CMAKE_SOURCE_DIR}/tests/simulation)
target_link_libraries(integrator_bench PRIVATE kneesim_simulation)
kneesim_warnings(integrator_bench)
