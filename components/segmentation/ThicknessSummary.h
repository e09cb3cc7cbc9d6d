#pragma once
// Regional thickness summaries and thickness_summary.csv.
// Regions (physical LPS [mm]; x to the patient's left; medial is +x in a right knee, -x in a left knee; the
// medial-lateral split is the middle of the cartilage's own x extent):
//   tibial   medial, lateral                      (the OAI's MT and LT plates; Eckstein et al. 2006);
//   femoral  central_medial, central_lateral      (approximating the OAI's weight-bearing cMF and cLF: the part
//            of each condyle whose direction from the slice's bone centre lies within 30 degrees of inferior
//            in the sagittal plane; the OAI bounds it by the trochlear notch and 60 % of the way to the
//            posterior end, landmarks this pipeline does not detect);
//   patellar none beyond all.
// Statistics over the articular surface's vertices, weighted by vertex area: mean and SD of the nearest-point
// thickness. volume_mm3: for `all` the volume the closed cartilage surface encloses, for a region the sum of
// its articular triangles' area times their mean corner thickness. triangles: for `all` those of the closed
// surface, for a region its articular triangles.
// The CSV (header cartilage,region,mean_mm,sd_mm,volume_mm3,triangles; one row per cartilage with region all,
// then its regions) starts with '#' lines stating the image's geometry.
#include "geometry/TriangleMesh.h"
#include "segmentation/PointsFile.h"
#include "segmentation/ThicknessMap.h"

#include <functional>
#include <string>
#include <vector>

namespace kneesim::segmentation {

enum class KneeSide { Right, Left };

struct SummaryRow {
  std::string cartilage, region;
  double meanMm = 0, sdMm = 0, volumeMm3 = 0;
  std::size_t triangles = 0;
};

// Rows for one cartilage (all first). The mesh and thickness in mm; centreAt(p): the bone centre of the slice of p (the femoral central region lies within 30 degrees of inferior of it).
std::vector<SummaryRow> summariseThickness(CartilageKind kind, KneeSide side, const geometry::TriangleMesh& closedMm,
                                           const ThicknessMap& mapMm,
                                           const std::function<geometry::Vec3(const geometry::Vec3&)>& centreAt);

void writeThicknessSummary(const std::string& path, const std::vector<SummaryRow>& rows, const std::vector<std::string>& comments);

}  // namespace kneesim::segmentation
