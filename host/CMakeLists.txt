# The kneesim host executable.
add_executable(kneesim main.cpp BatchCommand.cpp CommandLine.cpp GaitCycleCommand.cpp HostSession.cpp InspectCommand.cpp KneeReportCommand.cpp ListTypesCommand.cpp MrModelCommand.cpp SegmentCommand.cpp ToolCommand.cpp)
# kneesim_contact_backend: --broadphase is parsed by its parseContactBackend.
target_link_libraries(kneesim PRIVATE kneesim_tools kneesim_batch kneesim_batch_cluster kneesim_contact_backend)
target_compile_definitions(kneesim PRIVATE KNEESIM_VERSION="${PROJECT_VERSION}")
# The plugins the host loads by default are built with it.
add_dependencies(kneesim kneesim_opensim_basics)
# The MR segmentation (SegmentationTool, kneesim segment) where imaging is built.
if(TARGET kneesim_segmentation)
  # kneesim mr-model builds the generated knee around the segmented cartilage (models/generated_knee).
  target_link_libraries(kneesim PRIVATE kneesim_segmentation kneesim_knee_generator)
  target_compile_definitions(kneesim PRIVATE KNEESIM_HAVE_SEGMENTATION=1)
endif()
kneesim_warnings(kneesim)
# kneesim batch --mpi hands over to kneesim-batch-mpi beside it (components/batch/cluster), built when MPI is found.
if(TARGET kneesim-batch-mpi)
  add_dependencies(kneesim kneesim-batch-mpi)
endif()
# `kneesim segment --pick IMAGE`: the point-picking page, where images can be read (ITK).
if(TARGET kneesim_imaging)
  target_sources(kneesim PRIVATE PickCommand.cpp)
  target_link_libraries(kneesim PRIVATE kneesim_imaging)
  target_compile_definitions(kneesim PRIVATE KNEESIM_HAVE_IMAGING=1)
endif()
