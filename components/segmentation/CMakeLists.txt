# Cartilage segmentation of MR images (thesis ch. 3): the per-slice pipeline (ITK's geodesic active contour and
# Canny edges in SliceFilters.cpp only; fuzzy C-means, rays and contours our own), the stacked label's surface,
# thickness maps and the SegmentationTool. Links imaging (ITK), geometry (meshes, writers) and tools (Tool).
find_package(ITK REQUIRED COMPONENTS ITKCommon ITKImageFeature ITKImageGradient ITKImageIntensity ITKLevelSets ITKSmoothing ITKAnisotropicSmoothing)
include(${ITK_USE_FILE})
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(kneesim_segmentation SHARED ${sources})
target_include_directories(kneesim_segmentation PUBLIC ${CMAKE_SOURCE_DIR}/components)
target_link_libraries(kneesim_segmentation PUBLIC kneesim_imaging kneesim_geometry kneesim_tools)
kneesim_warnings(kneesim_segmentation)
# GCC 12 reads itk::Size<2> past its end in code for other dimensions that is never instantiated for 2 (a false
# -Warray-bounds inside ITK's headers); the 2D filters' file alone leaves that warning out.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/SliceFilters.cpp PROPERTIES COMPILE_OPTIONS "-Wno-array-bounds")
