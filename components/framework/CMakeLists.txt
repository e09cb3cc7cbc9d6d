# Components, properties, sockets, the type registry, XML reading and writing, and plugin loading.
# No Simbody here: this is the part every plugin and tool shares.
add_library(kneesim_framework SHARED
  Component.cpp Diagnostics.cpp InputFiles.cpp OpenSim3ModelUpdate.cpp PluginLoader.cpp PropertyValue.cpp Registry.cpp XmlComponentReader.cpp
  WorkerPool.cpp XmlComponentWriter.cpp)
target_include_directories(kneesim_framework PUBLIC ${CMAKE_SOURCE_DIR}/components)
target_link_libraries(kneesim_framework PUBLIC tinyxml2::tinyxml2 kneesim_io Threads::Threads ${CMAKE_DL_LIBS})
kneesim_warnings(kneesim_framework)
