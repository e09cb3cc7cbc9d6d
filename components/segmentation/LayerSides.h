#pragma once
// Which side of a segmented cartilage layer a surface point lies on, from the rays that found the layer (thesis
// ch. 3, Fig. 17): every found ray gives an inner (bone-cartilage) and an outer (cartilage-soft tissue) boundary
// point, so each slice's contour is already labelled: its inner polyline (inner points of a run of found rays),
// its outer polyline, and the two chords at the run's ends (the first and the last ray's inner-to-outer chord),
// which are neither. A point of the closed surface takes the label of the nearest contour segment of the slices
// within two slices of it, and is kept on that side only when its normal lies within 60 degrees of the segment's
// own normal (in the slice, pointing away from the layer's other side); else it is on the rim (the layer's ends
// and sides, whose normals run along it). Nothing here depends on where the bone centre lies: the rays only
// order each pair of boundaries, inner nearer the centre.
#include "geometry/TriangleMesh.h"
#include "segmentation/RadialBoundaries.h"
#include "segmentation/SlicedVolume.h"

#include <map>
#include <vector>

namespace kneesim::segmentation {

enum class SurfaceSide : char { Rim, Outer, Inner };

class LayerSides {
 public:
  explicit LayerSides(const SlicedVolume& volume);
  // Slice k's rays (in-slice [mm], whole-slice coordinates, in order from P1 to P3); runs of at least minRun
  // consecutive found rays, as cartilageContours closes them.
  void addSlice(int slice, const std::vector<RayBoundary>& rays, int minRun = 3);
  bool empty() const { return bySlice_.empty(); }
  // p: a point of the closed surface, n its outward unit normal, physical [mm].
  SurfaceSide classify(const geometry::Vec3& p, const geometry::Vec3& n) const;

 private:
  struct Segment {
    geometry::Vec3 a, b;  // physical [mm]
    geometry::Vec3 m;     // unit normal of the segment in the slice, away from the layer's other side
    SurfaceSide side;
  };
  geometry::Vec3 physical(int slice, const Eigen::Vector2d& q) const;
  Eigen::Vector3d axis_;  // the slice index of p: (p - physical0_) . axis_
  Eigen::Vector3d physical0_, du_, dv_, dk_;  // slice coordinates (k, u, v) -> physical: physical0_ + k dk_ + u du_ + v dv_
  std::map<int, std::vector<Segment>> bySlice_;
};

}  // namespace kneesim::segmentation
