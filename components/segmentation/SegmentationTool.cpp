#include "segmentation/SegmentationTool.h"

#include "framework/Registry.h"
#include "imaging/ImageVolume.h"
#include "segmentation/CartilageSegmentation.h"
#include "segmentation/SegmentationOutputs.h"
#include "tools/ResultsDirectory.h"

#include <cstdio>
#include <filesystem>

namespace kneesim::segmentation {

namespace fs = std::filesystem;

const Choices<KneeSide>& kneeSideChoices() {
  static const Choices<KneeSide> c{{{KneeSide::Right, "right", {"r"}}, {KneeSide::Left, "left", {"l"}}}};
  return c;
}

const Choices<SweepArc>& sweepArcChoices() {
  static const Choices<SweepArc> c{{{SweepArc::Auto, "auto", {}}, {SweepArc::Short, "short", {}}, {SweepArc::Long, "long", {}}}};
  return c;
}

void SegmentationTool::validate(DiagnosticList& out) const {
  if (raysPerSlice() < 3) out.error(locationOf(raysPerSlice), describe() + ": rays_per_slice must be >= 3", "90 is the default");
  if (classes() < 2 || classes() > 8) out.error(locationOf(classes), describe() + ": fcm_classes must be 2..8", "3: dark, soft tissue, cartilage");
  if (!(fuzziness() > 1)) out.error(locationOf(fuzziness), describe() + ": fcm_fuzziness must be > 1", "2 is the usual choice");
  if (cartilageClassRank() < 1 || cartilageClassRank() > classes())
    out.error(locationOf(cartilageClassRank), describe() + ": cartilage_class_rank must be 1..fcm_classes", "1: the brightest class");
  if (diffusionIterations() < 0) out.error(locationOf(diffusionIterations), describe() + ": diffusion_iterations must be >= 0", "5, or 0 for none");
  if (!(gradientSigma() > 0)) out.error(locationOf(gradientSigma), describe() + ": gradient_sigma must be > 0 mm", "about two pixels, e.g. 0.6");
  if (!(seedRadius() > 0)) out.error(locationOf(seedRadius), describe() + ": bone_seed_radius must be > 0 mm", "a few mm, inside the bone");
  if (contourIterations() < 1) out.error(locationOf(contourIterations), describe() + ": bone_contour_iterations must be >= 1", "400");
  if (!(cannyVariance() > 0)) out.error(locationOf(cannyVariance), describe() + ": canny_variance must be > 0 mm^2", "about a pixel squared, e.g. 0.09");
  if (!(minThickness() >= 0) || !(maxThickness() > minThickness()))
    out.error(locationOf(maxThickness), describe() + ": need 0 <= min_thickness < max_thickness", "e.g. 0.3 and 8 mm");
  if (smoothingIterations() < 0) out.error(locationOf(smoothingIterations), describe() + ": smoothing_iterations must be >= 0", "10");
  if (targetTriangles() < 100) out.error(locationOf(targetTriangles), describe() + ": target_triangles must be >= 100", "40000 (thesis)");
  if (threads() < 1) out.error(locationOf(threads), describe() + ": threads must be >= 1", "the cores to use, e.g. 2");
}

SegmentationRunResult SegmentationTool::segment(const ToolOptions& options) const {
  SegmentationRunResult result;
  const std::string folder = options.resultsDirectoryOverride.empty() ? resolve(resultsDirectory()) : options.resultsDirectoryOverride;
  const PointsFile points = readPointsFile(resolve(pointsFile()));
  if (points.keySlices.empty())
    throw InputError(points.path + ": no points; give three points per key slice (PointsFile.h)");
  options.say("reading " + resolve(imageFile()));
  const SlicedVolume volume = SlicedVolume::fromImage(imaging::readImageVolume(resolve(imageFile())));
  volume.checkPoints(points);
  const std::string geometry = volume.geometryDescription();
  options.say(geometry);
  kneesim::createResultsDirectory(folder);

  SegmentationParameters prm;
  prm.slice.smoothing.iterations = diffusionIterations();
  prm.slice.bone.gradientSigma = gradientSigma();
  prm.slice.bone.initialRadius = seedRadius();
  prm.slice.bone.iterations = contourIterations();
  prm.slice.bone.propagationScaling = propagation();
  prm.slice.bone.curvatureScaling = curvature();
  prm.slice.bone.advectionScaling = advection();
  prm.slice.classes.classes = classes();
  prm.slice.classes.fuzziness = fuzziness();
  prm.slice.cartilageClassRank = cartilageClassRank();
  prm.slice.edges.variance = cannyVariance();
  prm.slice.rays.rays = raysPerSlice();
  prm.slice.rays.arc = sweepArc();
  prm.slice.rays.minThickness = minThickness();
  prm.slice.rays.maxThickness = maxThickness();
  prm.slice.rays.splitTouchingLayers = splitTouchingLayers();
  prm.smoothing.iterations = smoothingIterations();
  prm.targetTriangles = static_cast<std::size_t>(targetTriangles());
  prm.threads = threads();
  prm.side = kneeSide();

  std::vector<CartilageResult> results;
  std::vector<SummaryRow> rows;
  for (const auto& [kind, keys] : points.keySlices) {
    options.say(std::string("segmenting ") + cartilageName(kind) + " cartilage: key slices " + std::to_string(keys.front().slice) + " to " +
                std::to_string(keys.back().slice));
    CartilageResult r = segmentCartilage(volume, kind, keys, prm);
    if (!r.missedSlices.empty()) {
      std::string list;
      for (int s : r.missedSlices) list += " " + std::to_string(s);
      options.say(std::string("  no ") + cartilageName(kind) + " cartilage found on slices" + list + " (see segmentation_log.txt); the volume goes on");
    }
    result.missedSlices.emplace_back(cartilageName(kind), r.missedSlices);
    result.slices += static_cast<int>(r.slices.size());
    result.sliceSeconds += r.sliceSeconds;
    for (const auto& f : writeCartilageMeshes(folder, r, geometry, volume.shortGeometry())) result.meshFiles.push_back(f);
    rows.insert(rows.end(), r.summary.begin(), r.summary.end());
    results.push_back(std::move(r));
  }
  result.summaryFile = (fs::path(folder) / "thickness_summary.csv").string();
  writeThicknessSummary(result.summaryFile, rows, {geometry, "thickness: nearest-point from the articular surface to the bone side, area-weighted over vertices"});
  std::vector<std::string> parameters;
  for (const PropertyBase* p : properties())
    if (const auto* v = dynamic_cast<const ValuePropertyBase*>(p)) parameters.push_back(v->name() + " = " + v->text());
  result.logFile = writeSegmentationLog(folder, results, geometry, parameters);
  result.geometry = geometry;
  result.cartilages = std::move(results);
  char line[160];
  std::snprintf(line, sizeof line, "done: %d slices, %.3f s per slice; %s", result.slices,
                result.slices ? result.sliceSeconds / result.slices : 0.0, result.summaryFile.c_str());
  options.say(line);
  return result;
}

void SegmentationTool::run(Registry&, PluginLoader&, const ToolOptions& options) { segment(options); }

void registerSegmentationTypes(Registry& registry) {
  registry.add<SegmentationTool>("Cartilage segmentation of an MR image from key-slice points (thesis ch. 3)");
}

}  // namespace kneesim::segmentation
