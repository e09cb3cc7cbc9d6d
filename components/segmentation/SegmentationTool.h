#pragma once
// <SegmentationTool>: femoral, tibial and patellar cartilage from an MR image and the key-slice points of a
// user (thesis ch. 3), run by `kneesim run SETUP.xml` or `kneesim segment SETUP.xml`:
//
//   <SegmentationTool name="dess">
//     <image_file>knee.nii.gz</image_file>               DICOM folder, NIfTI, NRRD or MetaImage
//     <points_file>points.csv</points_file>              PointsFile.h's format
//     <knee_side>right</knee_side>
//   </SegmentationTool>
//
// Every cartilage of the points file is segmented (CartilageSegmentation.h); the outputs are those of
// SegmentationOutputs.h and thickness_summary.csv, in results_directory. Paths are relative to the setup file.
#include "framework/EnumProperty.h"
#include "segmentation/CartilageSegmentation.h"
#include "segmentation/RadialBoundaries.h"
#include "segmentation/ThicknessSummary.h"
#include "tools/Tool.h"

namespace kneesim::segmentation {

const Choices<KneeSide>& kneeSideChoices();
const Choices<SweepArc>& sweepArcChoices();

struct SegmentationRunResult {
  std::string summaryFile, logFile;
  std::vector<std::string> meshFiles;
  std::vector<std::pair<std::string, std::vector<int>>> missedSlices;  // per cartilage
  int slices = 0;
  double sliceSeconds = 0;
  std::string geometry;                    // SlicedVolume::geometryDescription() of the image
  std::vector<CartilageResult> cartilages;  // in the points file's order: surfaces and thickness maps [mm, LPS]
};

class SegmentationTool : public Tool {
  KNEESIM_COMPONENT(SegmentationTool)
 public:
  Property<std::string> imageFile{this, "image_file", Required{}, "", "The MR image: DICOM folder, .nii/.nii.gz, .nrrd/.nhdr or .mha/.mhd"};
  Property<std::string> pointsFile{this, "points_file", Required{}, "", "Key-slice points (CSV: components/segmentation/PointsFile.h)"};
  Property<std::string> resultsDirectory{this, "results_directory", "ResultsSegmentation", "", "Output folder, relative to the setup file"};
  EnumProperty<KneeSide> kneeSide{this, "knee_side", KneeSide::Right, kneeSideChoices(), "Which knee: sets medial and lateral in the regions"};
  Property<int> raysPerSlice{this, "rays_per_slice", 90, "", "Rays from the bone centre over the sector (thesis Fig. 16: the user's choice)"};
  EnumProperty<SweepArc> sweepArc{this, "sweep_arc", SweepArc::Auto, sweepArcChoices(),
                                  "Which arc from P1 to P3 the rays sweep: short, long, or auto (the one finding more cartilage)"};
  Property<int> classes{this, "fcm_classes", 3, "", "Fuzzy C-means classes: dark, soft tissue, cartilage (thesis ch. 3)"};
  Property<double> fuzziness{this, "fcm_fuzziness", 2.0, "", "Fuzzy C-means exponent m > 1 (Bezdek 1981: 2)"};
  Property<int> cartilageClassRank{this, "cartilage_class_rank", 1, "", "Cartilage is the n-th brightest class: 1 where it is brightest; 2 on DESS, whose fluid is brighter (pyKNEEr DESS slice 25)"};
  Property<int> diffusionIterations{this, "diffusion_iterations", 5, "",
                                    "Curvature anisotropic diffusion iterations before the classes and edges (ITK Software Guide example: 5; 0: none)"};
  Property<double> gradientSigma{this, "gradient_sigma", 0.6, "mm", "Gaussian of the active contour's gradient (about 2 pixels)"};
  Property<double> seedRadius{this, "bone_seed_radius", 2.0, "mm", "Seed disc of the bone's active contour, smaller than the bone (thesis)"};
  Property<int> contourIterations{this, "bone_contour_iterations", 400, "", "Active contour iterations (fills a 25 mm bone at 0.3 mm pixels)"};
  Property<double> propagation{this, "bone_propagation_scaling", 1.0, "", "Active contour balloon force (ITK Software Guide example: 1)"};
  Property<double> curvature{this, "bone_curvature_scaling", 1.0, "", "Active contour smoothness (ITK Software Guide example: 1)"};
  Property<double> advection{this, "bone_advection_scaling", 1.0, "", "Active contour attraction to edges (ITK Software Guide example: 1)"};
  Property<double> cannyVariance{this, "canny_variance", 0.09, "mm^2", "Canny's Gaussian variance (sigma 0.3 mm: one pixel)"};
  Property<double> minThickness{this, "min_thickness", 0.3, "mm", "Thinner layers on a ray are noise (cartilage is 1-6 mm)"};
  Property<double> maxThickness{this, "max_thickness", 8.0, "mm", "Thicker first layers on a ray are not cartilage"};
  Property<bool> splitTouchingLayers{this, "split_touching_layers", true, "",
                                     "A layer whose intensity dips between two cartilage levels (touching layers) ends at the dip"};
  Property<int> smoothingIterations{this, "smoothing_iterations", 10, "", "Taubin lambda|mu smoothing iterations (Taubin 1995)"};
  Property<int> targetTriangles{this, "target_triangles", 40000, "", "Triangles per cartilage surface after decimation (thesis: ~40,000)"};
  Property<int> threads{this, "threads", 2, "", "Slices segmented at once"};

  void validate(DiagnosticList& out) const override;
  void run(Registry& registry, PluginLoader& plugins, const ToolOptions& options) override;
  // run() with the result (for tests and benches).
  SegmentationRunResult segment(const ToolOptions& options) const;
};

void registerSegmentationTypes(Registry& registry);

}  // namespace kneesim::segmentation
