// Phantoms from a real label map (issue 18's judge): DESS-like images of pymskt's manually labelled right
// knee at SNR 10, 20 and 40 with partial volume and a bias field (imaging/DessPhantom.h), key-slice points
// derived from the labels on every 5th slice (and the first and last slice of each cartilage, as a user would
// click them), written as NRRD and points files v1; then, where the segmentation is built, each phantom
// segmented from those points and judged against the labels: Dice, mean absolute thickness error against the
// thickness computed the same way from the labels (same iso-surface, smoothing, decimation and thickness map),
// and symmetric surface distance, one table per SNR.
//
//   build/bin/phantom_bench [--labels FILE.nrrd] [--out DIR] [--snr SNR (one of them; default 10, 20 and 40)]
//                           [--errors FILE.csv (per reference articular vertex: slice, in-slice u and v, reference
//                            thickness, segmented minus reference, distance to the articular surface's edge)]
#include "imaging/DessPhantom.h"
#include "imaging/ImageVolume.h"
#include "imaging/SegmentationMetrics.h"

#ifdef KNEESIM_HAVE_SEGMENTATION
#include "segmentation/CartilageSegmentation.h"
#include "segmentation/IsoSurface.h"
#include "segmentation/KeySliceInterpolation.h"
#include "segmentation/MeshDecimation.h"
#include "segmentation/MeshSmoothing.h"
#include "segmentation/RadialBoundaries.h"
#include "segmentation/SlicedVolume.h"
#endif

#include <chrono>
#include <cstdlib>
#include <cmath>
#include <limits>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <string>
#include <vector>

using namespace kneesim;
namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

struct CartilageSpec {
  const char* name;          // as in the points file
  std::vector<int> labels;   // cartilage labels of the label map
  std::vector<int> bone;     // its bone
};

// The key slices of every 5th slice, plus the first and last slice with cartilage (so the segmented range
// spans the cartilage, as a user clicking its ends would make it).
std::vector<imaging::DerivedKeySlice> keySlices(const imaging::Mask3& cartilage, const imaging::Mask3& bone) {
  std::vector<imaging::DerivedKeySlice> all = imaging::keySlicesFromMasks(cartilage, bone, 1);
  std::vector<imaging::DerivedKeySlice> keys;
  for (std::size_t n = 0; n < all.size(); ++n)
    if (n == 0 || n + 1 == all.size() || all[n].slice % 5 == 0) keys.push_back(all[n]);
  return keys;
}

#ifdef KNEESIM_HAVE_SEGMENTATION
segmentation::CartilageKind kindOf(const std::string& name) {
  return name == "femoral" ? segmentation::CartilageKind::Femoral
         : name == "tibial" ? segmentation::CartilageKind::Tibial : segmentation::CartilageKind::Patellar;
}

std::vector<segmentation::KeySlicePoints> toKeys(const std::vector<imaging::DerivedKeySlice>& derived) {
  std::vector<segmentation::KeySlicePoints> keys;
  for (const auto& d : derived) {
    segmentation::KeySlicePoints k;
    k.slice = d.slice;
    for (std::size_t r = 0; r < 3; ++r) k.p[r] = {d.p[r][0], d.p[r][1], d.p[r][2]};
    keys.push_back(k);
  }
  return keys;
}

// The reference surface: the labels' footprint fraction through the segmentation's own surface steps.
geometry::TriangleMesh referenceSurface(const imaging::Image3f& fraction, const segmentation::SegmentationParameters& prm) {
  segmentation::ScalarGrid grid;
  const auto size = fraction.GetLargestPossibleRegion().GetSize();
  // one empty layer around, so the surface closes where cartilage touches the field of view
  grid.size = {static_cast<int>(size[0]) + 2, static_cast<int>(size[1]) + 2, static_cast<int>(size[2]) + 2};
  grid.values.assign(static_cast<std::size_t>(grid.size[0]) * grid.size[1] * grid.size[2], 0.0f);
  for (int k = 0; k < static_cast<int>(size[2]); ++k)
    for (int j = 0; j < static_cast<int>(size[1]); ++j)
      for (int i = 0; i < static_cast<int>(size[0]); ++i) grid.at(i + 1, j + 1, k + 1) = fraction.GetPixel({{i, j, k}});
  Eigen::Matrix3d D;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) D(r, c) = fraction.GetDirection()[static_cast<unsigned>(r)][static_cast<unsigned>(c)];
  const Eigen::Vector3d s(fraction.GetSpacing()[0], fraction.GetSpacing()[1], fraction.GetSpacing()[2]);
  grid.A = D * s.asDiagonal();
  const auto o = fraction.GetOrigin();
  grid.b = Eigen::Vector3d(o[0], o[1], o[2]) - grid.A * Eigen::Vector3d::Ones();
  geometry::TriangleMesh mesh = segmentation::extractIsoSurface(grid, 0.5f);
  segmentation::smoothTaubin(mesh, prm.smoothing);
  segmentation::decimateMesh(mesh, prm.targetTriangles);
  return mesh;
}

// The vertices on the edge of an open surface (on an edge of one triangle).
std::vector<geometry::Vec3> boundaryVertices(const geometry::TriangleMesh& m) {
  std::map<std::pair<int, int>, int> uses;
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      ++uses[{std::min(a, b), std::max(a, b)}];
    }
  std::vector<char> on(m.vertices_B.size(), 0);
  for (const auto& [e, n] : uses)
    if (n == 1) on[static_cast<std::size_t>(e.first)] = on[static_cast<std::size_t>(e.second)] = 1;
  std::vector<geometry::Vec3> out;
  for (std::size_t i = 0; i < on.size(); ++i)
    if (on[i]) out.push_back(m.vertices_B[i]);
  return out;
}

// Per query point, the distance to the nearest of `targets` (brute force: a bench, tens of thousands of points);
// nearest (if given) receives the index of that target.
std::vector<double> nearestDistances(const std::vector<geometry::Vec3>& queries, const std::vector<geometry::Vec3>& targets,
                                     std::vector<std::size_t>* nearest = nullptr) {
  std::vector<double> d(queries.size(), std::numeric_limits<double>::infinity());
  if (nearest) nearest->assign(queries.size(), 0);
  for (std::size_t i = 0; i < queries.size(); ++i)
    for (std::size_t j = 0; j < targets.size(); ++j) {
      const double e = (targets[j] - queries[i]).squaredNorm();
      if (e < d[i]) {
        d[i] = e;
        if (nearest) (*nearest)[i] = j;
      }
    }
  for (double& x : d) x = std::sqrt(x);
  return d;
}
#endif

}  // namespace

int main(int argc, char** argv) {
  std::string labelsPath = std::string(KNEESIM_SHARED_DATA) + "/mri/pymskt/SAG_3D_DESS_RIGHT_bones_cart_men_fib-label.nrrd";
  std::string outDir = "phantoms";
  std::vector<double> snrs = {10.0, 20.0, 40.0};
  std::FILE* dumpErrors = nullptr;  // --errors FILE.csv: every reference articular vertex's error, for where it is
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--labels") labelsPath = argv[i + 1];
    else if (a == "--out") outDir = argv[i + 1];
    else if (a == "--snr") snrs = {std::atof(argv[i + 1])};
    else if (a == "--errors") {
      dumpErrors = std::fopen(argv[i + 1], "w");
      if (!dumpErrors) {
        std::cerr << "phantom_bench: cannot write " << argv[i + 1] << "\n";
        return 1;
      }
      std::fprintf(dumpErrors, "snr,cartilage,where,slice,u_mm,v_mm,reference_mm,error_mm,to_edge_mm\n");
    }
  }
  try {
    fs::create_directories(outDir);
    auto t = Clock::now();
    const imaging::ImageVolume labels = imaging::readImageVolume(labelsPath);
    std::cout << "labels " << labelsPath << ": " << imaging::describeGeometry(labels) << " (" << since(t) << " s)\n";
    t = Clock::now();
    const imaging::PhantomOptions base;
    const imaging::LabelFootprint footprint(*labels.image, base);
    const imaging::DessTissueIntensities tissue;
    const auto clean = footprint.intensities(tissue);
    imaging::ImageVolume gridVolume{clean, "phantom", imaging::orientationLetters(*clean), {}, ""};
    std::cout << "phantom grid: " << imaging::describeGeometry(gridVolume) << " (intensities " << since(t) << " s)\n";

    const std::vector<CartilageSpec> cartilages = {{"femoral", {1}, {5}}, {"tibial", {2, 3}, {6}}};
    std::map<std::string, std::vector<imaging::DerivedKeySlice>> points;
    std::map<std::string, imaging::Mask3::Pointer> references;
    std::map<std::string, imaging::Image3f::Pointer> fractions;
    for (const auto& c : cartilages) {
      fractions[c.name] = footprint.fraction(c.labels);
      references[c.name] = footprint.mask(c.labels);
      points[c.name] = keySlices(*references[c.name], *footprint.mask(c.bone));
      std::cout << c.name << ": " << points[c.name].size() << " key slices, " << points[c.name].front().slice << " .. "
                << points[c.name].back().slice << "\n";
    }
    imaging::writeKeySlicePoints(outDir + "/points.csv", points,
                                 {"derived from " + labelsPath + " on every 5th slice of the phantom grid, and each "
                                  "cartilage's first and last slice (bench/phantoms/phantom_bench.cpp)",
                                  "image: phantom_snr*.nrrd, " + imaging::describeGeometry(gridVolume)});
    for (const double snr : snrs) {
      imaging::PhantomOptions o = base;
      o.snr = snr;
      const auto image = imaging::degrade(*clean, tissue.cartilage, o);
      const std::string path = outDir + "/phantom_snr" + std::to_string(static_cast<int>(snr)) + ".nrrd";
      imaging::writeImageVolume(*image, path);
      std::cout << "wrote " << path << "\n";
#ifdef KNEESIM_HAVE_SEGMENTATION
      imaging::ImageVolume v{image, path, imaging::orientationLetters(*image), {}, ""};
      const segmentation::SlicedVolume volume = segmentation::SlicedVolume::fromImage(v);
      const segmentation::SegmentationParameters prm;
      std::printf("\nSNR %.0f\n| cartilage | Dice | thickness MAE [mm] | thickness bias [mm] | ASSD [mm] | s/slice | missed slices |\n"
                  "|---|---|---|---|---|---|---|\n", snr);
      std::map<std::string, segmentation::CartilageResult> segmented, reference;
      std::map<std::string, std::vector<double>> errors;
      for (const auto& c : cartilages) {
        const auto r = segmentation::segmentCartilage(volume, kindOf(c.name), toKeys(points[c.name]), prm);
        segmentation::CartilageResult ref;
        ref.kind = r.kind;
        ref.points = r.points;
        ref.surfaceMm = referenceSurface(*fractions[c.name], prm);
        // Its sides the same way as the segmentation's: the same rays from the same points, cast on the labels'
        // footprint fraction (inner where it rises through 1/2, outer where it falls), label the contours.
        const imaging::ImageVolume fractionImage{fractions[c.name], "fraction", imaging::orientationLetters(*fractions[c.name]), {}, ""};
        const segmentation::SlicedVolume fractionVolume = segmentation::SlicedVolume::fromImage(fractionImage);
        segmentation::LayerSides sides(fractionVolume);
        for (const auto& q : ref.points)
          sides.addSlice(q.slice, segmentation::castRadialRays(fractionVolume.slice(q.slice), segmentation::SliceMask{}, q.q[0], q.q[1], q.q[2], prm.slice.rays).rays);
        ref.thickness = segmentation::computeThickness(ref.surfaceMm, segmentation::raySides(sides));
        const double dice = imaging::diceCoefficient(*imaging::voxelizeClosedSurface(r.surfaceMm, *image), *references[c.name]);
        const auto distance = imaging::symmetricSurfaceDistance(r.surfaceMm, ref.surfaceMm);
        const auto thickness = imaging::compareThickness(r.thickness.articular.vertices_B, r.thickness.nearest,
                                                         ref.thickness.articular.vertices_B, ref.thickness.nearest, 1.0, &errors[c.name]);
        std::printf("| %s | %.3f | %.3f | %+.3f | %.3f | %.3f | %zu |\n", c.name, dice, thickness.meanAbsolute,
                    thickness.meanSigned, distance.symmetric, r.sliceSeconds / static_cast<double>(r.points.size()),
                    r.missedSlices.size());
        segmented[c.name] = r;
        reference[c.name] = std::move(ref);
      }
      // Where the thickness error is: reference articular vertices within 1 mm of the other cartilage's articular
      // surface (the layers touch: no tissue between them on the image), within 2 mm of the articular surface's
      // edge (the rim, where thickness falls to 0), and the rest. The rim is split by the direction to its nearest
      // edge vertex: mostly across the slices (the cartilage's medial or lateral end, seen by the 1.5 mm slices'
      // partial volume) or mostly in the slice (its anterior or posterior end, where a slice's contour closes).
      std::printf("\n| cartilage | where | vertices | thickness MAE [mm] | bias [mm] |\n|---|---|---|---|---|\n");
      for (const auto& c : cartilages) {
        const auto& ref = reference[c.name].thickness;
        const auto& other = reference[c.name == std::string("femoral") ? "tibial" : "femoral"].thickness.articular.vertices_B;
        const std::vector<geometry::Vec3> edge = boundaryVertices(ref.articular);
        const std::vector<double> toOther = nearestDistances(ref.articular.vertices_B, other);
        std::vector<std::size_t> nearestEdge;
        const std::vector<double> toEdge = nearestDistances(ref.articular.vertices_B, edge, &nearestEdge);
        const char* names[4] = {"touching", "rim across slices", "rim in slice", "interior"};
        double n[4] = {0, 0, 0, 0}, abs[4] = {0, 0, 0, 0}, sum[4] = {0, 0, 0, 0};
        const std::vector<double>& e = errors[c.name];
        for (std::size_t i = 0; i < e.size(); ++i) {
          if (!std::isfinite(e[i])) continue;
          int k = 3;
          if (toOther[i] <= 1.0) k = 0;
          else if (toEdge[i] <= 2.0) {
            const Eigen::Vector3d a = volume.toSlice(ref.articular.vertices_B[i]), b = volume.toSlice(edge[nearestEdge[i]]);
            const double across = std::abs(b[0] - a[0]) * volume.sliceSpacing(), within = std::hypot(b[1] - a[1], b[2] - a[2]);
            k = across >= within ? 1 : 2;
          }
          n[k] += 1, abs[k] += std::abs(e[i]), sum[k] += e[i];
          if (dumpErrors) {
            const Eigen::Vector3d a = volume.toSlice(ref.articular.vertices_B[i]);
            std::fprintf(dumpErrors, "%.0f,%s,%s,%.2f,%.2f,%.2f,%.3f,%.3f,%.2f\n", snr, c.name, names[k], a[0], a[1], a[2], ref.nearest[i], e[i], toEdge[i]);
          }
        }
        const double total = n[0] + n[1] + n[2] + n[3];
        for (int k = 0; k < 4; ++k)
          std::printf("| %s | %s | %.0f %% | %.3f | %+.3f |\n", c.name, names[k], 100 * n[k] / std::max(1.0, total),
                      n[k] > 0 ? abs[k] / n[k] : 0.0, n[k] > 0 ? sum[k] / n[k] : 0.0);
      }
      std::fflush(stdout);
#endif
    }
#ifndef KNEESIM_HAVE_SEGMENTATION
    std::cout << "\nthe segmentation area (components/segmentation) is not built here: phantoms and points are written, "
                 "the table per SNR needs it (kneesim segment SETUP.xml on "
              << outDir << "/phantom_snr*.nrrd with " << outDir << "/points.csv)\n";
#endif
  } catch (const std::exception& e) {
    std::cerr << "phantom_bench: " << e.what() << "\n";
    return 1;
  }
  if (dumpErrors) std::fclose(dumpErrors);
  return 0;
}
