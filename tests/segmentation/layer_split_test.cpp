// Two overlapping layers split between their bones (segmentation/LayerSplit.h): mr-model's contact surfaces where the
// femoral and tibial segmentations run through each other.
#include "geometry/MeshGenerators.h"
#include "segmentation/LayerSplit.h"

#include <catch2/catch.hpp>

using namespace kneesim;

namespace {

// A flat layer over the bone side z = 0 [mm] with its articular surface at z = top (20 x 20 mm, 1 mm cells).
segmentation::ThicknessMap flatLayer(double top) {
  segmentation::ThicknessMap m;
  m.inner = geometry::makeGridPatch(20, 20, 20, 20, 0.0);
  m.articular = geometry::makeGridPatch(20, 20, 20, 20, top);
  m.nearest.assign(m.articular.vertices_B.size(), top);
  return m;
}

}  // namespace

TEST_CASE("OverlappingLayersMeetMidwayBetweenTheirBones", "[segmentation][split]") {
  // Bones 4 mm apart (z = 0 and z = 4); the layer reaches z = 3, 1 mm into the other layer's 2 mm: every articular
  // vertex is nearer the other bone, and moves down to z = 2, 2 mm from each bone, 2 mm thick.
  segmentation::ThicknessMap layer = flatLayer(3.0);
  const geometry::TriangleMesh otherBone = geometry::makeGridPatch(20, 20, 20, 20, 4.0);
  const segmentation::LayerSplitResult r = segmentation::splitAgainstOtherBone(layer, otherBone);
  CHECK(r.moved == layer.articular.vertices_B.size());
  CHECK(r.largestMove == Approx(1.0).margin(1e-6));
  for (std::size_t i = 0; i < layer.articular.vertices_B.size(); ++i) {
    CHECK(layer.articular.vertices_B[i].z() == Approx(2.0).margin(1e-6));
    CHECK(layer.nearest[i] == Approx(2.0).margin(1e-6));
  }
}

TEST_CASE("LayersThatDoNotReachTheMidwaySurfaceStayAsSegmented", "[segmentation][split]") {
  segmentation::ThicknessMap layer = flatLayer(1.5);
  const geometry::TriangleMesh otherBone = geometry::makeGridPatch(20, 20, 20, 20, 4.0);
  const segmentation::LayerSplitResult r = segmentation::splitAgainstOtherBone(layer, otherBone);
  CHECK(r.moved == 0);
  for (std::size_t i = 0; i < layer.articular.vertices_B.size(); ++i) CHECK(layer.articular.vertices_B[i].z() == 1.5);
}
