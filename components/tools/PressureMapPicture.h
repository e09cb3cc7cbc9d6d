#pragma once
// A picture of a contact pressure map: the casting surface's triangles, posed in ground as the contact's VTP
// frames hold them (ElasticFoundationContact::writeFrame), seen from above along a view axis (for a tibial
// insert: its articular surface's mean normal, the tibia's long axis), each filled with the colour of its
// pressure, as an SVG with a colour bar in MPa. Triangles out of contact (p <= 0) are light grey. The
// colour map is viridis-like (five anchors of matplotlib's viridis, linear between them): dark blue-violet
// at 0, yellow at the bar's top, perceptually ordered and readable in grey print.
#include "geometry/TriangleMesh.h"

#include <array>
#include <string>
#include <vector>

namespace kneesim {

// "#rrggbb" of pressure p on a bar from 0 to pMax [Pa]; p <= 0: kNoContactColour; p >= pMax: the top colour.
std::string pressureColour(double p, double pMax);
constexpr const char* kNoContactColour = "#d9d9d9";

struct PressureMapView {
  geometry::Vec3 towardViewer_G = geometry::Vec3::UnitY();  // unit; the picture looks along its opposite
  geometry::Vec3 right_G = geometry::Vec3::UnitZ();         // unit, normal to towardViewer_G; up is towardViewer x right
};
// The view from above a surface: towardViewer = its area-weighted mean normal; right = ground's `rightHint_G`
// (OpenSim's +z: lateral for a right knee) projected onto the picture plane (x if z is along the normal).
PressureMapView topView(const geometry::TriangleMesh& mesh_G, const geometry::Vec3& rightHint_G = geometry::Vec3::UnitZ());

struct PressureMapMarker {
  geometry::Vec3 p_G;  // e.g. a region's centre of pressure
  std::string label;
};

struct PressureMapPicture {
  struct Triangle {
    std::array<std::array<double, 2>, 3> uv;  // picture coordinates [mm]: u right, v up
    double depth = 0;                         // along towardViewer [mm]: drawn in increasing order
    double pressure = 0;                      // [Pa]
    std::string colour;
  };
  std::vector<Triangle> triangles;  // in drawing order (farthest first)
  struct Marker {
    std::array<double, 2> uv;
    std::string label;
  };
  std::vector<Marker> markers;
  double pMax = 0;  // top of the colour bar [Pa]
  std::string title, rightLabel, upLabel;
};

// The picture of one frame. pressure_Pa: one value per triangle (the VTP's pressure_Pa cell array); pMax > 0:
// the bar's top (the same for pictures to be compared), else the frame's largest pressure.
PressureMapPicture pressureMapPicture(const geometry::TriangleMesh& mesh_G, const std::vector<double>& pressure_Pa, const PressureMapView& view,
                                      double pMax, const std::vector<PressureMapMarker>& markers = {});

// The picture as SVG text (width x height pixels), with the colour bar and a 10 mm scale bar. Triangles of one
// colour share one path (the file stays small for 15,000-triangle inserts).
std::string pressureMapSvg(const PressureMapPicture& picture, int width = 560, int height = 440);

}  // namespace kneesim
