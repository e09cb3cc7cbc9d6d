# Model generators: programs that write .osim models and their meshes into a chosen folder.
# They build the model's components in memory (the plugins' own types) and write them with the framework's
# XmlComponentWriter, and their meshes with the geometry core's writers.
add_library(kneesim_knee_generator STATIC generated_knee/KneeGenerator.cpp)
target_include_directories(kneesim_knee_generator PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/generated_knee)
target_link_libraries(kneesim_knee_generator PUBLIC kneesim_geometry kneesim_paths kneesim_opensim_basics kneesim_ligaments kneesim_contact)
kneesim_warnings(kneesim_knee_generator)
add_executable(kneesim_make_knee generated_knee/make_knee_main.cpp)
target_link_libraries(kneesim_make_knee PRIVATE kneesim_knee_generator)
kneesim_warnings(kneesim_make_knee)
