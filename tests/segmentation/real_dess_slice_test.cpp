// The per-slice pipeline on a real scan: slice 25 of the pyKNEEr 3T DESS of a right knee (../shared/data/mri/
// pykneer-dess, 512 x 512 x 80, 0.3125 x 0.3125 x 1.5 mm, orientation ASL), a medial-lateral pass through a femoral
// condyle. Points picked by eye on a rendering of the slice (in-slice mm): anterior start (57.8, 67.2), bone centre
// (76.6, 82.8), posterior end (98.4, 73.4). Fluid is brighter than cartilage on DESS: cartilage is the second class.
#include "RealData.h"
#include "imaging/ImageVolume.h"
#include "segmentation/SlicePipeline.h"
#include "segmentation/SlicedVolume.h"

#include <catch2/catch.hpp>

using namespace kneesim::segmentation;

TEST_CASE("FemoralCartilageOfARealDessSliceIsFoundOnNearlyEveryRay", "[segmentation][real_data]") {
  const std::string folder = kneesim::test::realData("mri/pykneer-dess");
  if (folder.empty()) return;
  const SlicedVolume volume = SlicedVolume::fromImage(kneesim::imaging::readImageVolume(folder));
  REQUIRE(volume.sliceCount() == 80);
  SlicePoints points;
  points.slice = 25;
  points.q = {Eigen::Vector2d(57.8, 67.2), Eigen::Vector2d(76.6, 82.8), Eigen::Vector2d(98.4, 73.4)};
  SliceParameters prm;
  prm.cartilageClassRank = 2;
  const SliceOutcome o = segmentSlice(volume.slice(25), points, prm);
  REQUIRE(o.found);
  // Of 90: 85 without the noise smoothing (SliceParameters::smoothing, iterations 0), 79 with it (the ITK example's 5
  // iterations), which also moves the mean ray thickness from 2.63 to 1.80 mm; without labels for this scan neither is
  // known to be closer (on the phantoms of bench/README.md the smoothing is better at every SNR).
  CHECK(o.hits >= 75);
  double sum = 0;
  int n = 0;
  for (const RayBoundary& b : o.boundaries)
    if (b.found) sum += b.tOuter - b.tInner, ++n;
  // Femoral condyle cartilage is ~2-3 mm on 3T DESS (Eckstein et al. 2006); the rays also take in the tibial
  // cartilage where the two touch, so the mean is an upper figure.
  CHECK(sum / n > 1.5);
  CHECK(sum / n < 3.5);
}
