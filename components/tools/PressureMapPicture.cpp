#include "tools/PressureMapPicture.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

namespace kneesim {

namespace {

// Five anchors of matplotlib's viridis (its values at 0, 0.25, 0.5, 0.75 and 1).
constexpr double kAnchors[5][3] = {{68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}};

std::string hex(double r, double g, double b) {
  char s[8];
  auto c = [](double v) { return static_cast<int>(std::lround(std::clamp(v, 0.0, 255.0))); };
  std::snprintf(s, sizeof s, "#%02x%02x%02x", c(r), c(g), c(b));
  return s;
}

std::string esc(const std::string& s) {
  std::string o;
  for (char c : s) o += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : std::string(1, c);
  return o;
}

// The colour of bar level k of kLevels (quantised so that one path holds each colour).
constexpr int kLevels = 65;  // 64 steps: 0, 1/4, 1/2 and 3/4 are levels (the anchors)

}  // namespace

std::string pressureColour(double p, double pMax) {
  if (!(p > 0)) return kNoContactColour;
  const double x = pMax > 0 ? std::clamp(p / pMax, 0.0, 1.0) : 1.0;
  const double at = 4 * (std::floor(x * (kLevels - 1) + 0.5) / (kLevels - 1));  // quantised, 0..4
  const int k = std::min(3, static_cast<int>(at));
  const double w = at - k;
  return hex(kAnchors[k][0] + w * (kAnchors[k + 1][0] - kAnchors[k][0]), kAnchors[k][1] + w * (kAnchors[k + 1][1] - kAnchors[k][1]),
             kAnchors[k][2] + w * (kAnchors[k + 1][2] - kAnchors[k][2]));
}

PressureMapView topView(const geometry::TriangleMesh& mesh, const geometry::Vec3& rightHint) {
  geometry::Vec3 n = geometry::Vec3::Zero();
  for (const geometry::Tri& t : mesh.triangles) {
    const geometry::Vec3 &a = mesh.vertices_B[t[0]], &b = mesh.vertices_B[t[1]], &c = mesh.vertices_B[t[2]];
    n += (b - a).cross(c - a);  // twice the area times the unit normal
  }
  PressureMapView view;
  if (n.norm() > 0) view.towardViewer_G = n.normalized();
  geometry::Vec3 right = rightHint - rightHint.dot(view.towardViewer_G) * view.towardViewer_G;
  if (right.norm() < 1e-6) right = geometry::Vec3::UnitX() - view.towardViewer_G.x() * view.towardViewer_G;
  view.right_G = right.normalized();
  return view;
}

PressureMapPicture pressureMapPicture(const geometry::TriangleMesh& mesh, const std::vector<double>& pressure, const PressureMapView& view,
                                      double pMax, const std::vector<PressureMapMarker>& markers) {
  PressureMapPicture pic;
  const geometry::Vec3 up = view.towardViewer_G.cross(view.right_G);
  auto uv = [&](const geometry::Vec3& p) { return std::array<double, 2>{1e3 * p.dot(view.right_G), 1e3 * p.dot(up)}; };
  if (!(pMax > 0))
    for (double p : pressure) pMax = std::max(pMax, p);
  pic.pMax = pMax;
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    const geometry::Tri& t = mesh.triangles[i];
    PressureMapPicture::Triangle tri;
    double depth = 0;
    for (int k = 0; k < 3; ++k) {
      const geometry::Vec3& v = mesh.vertices_B[t[k]];
      tri.uv[k] = uv(v);
      depth += 1e3 * v.dot(view.towardViewer_G) / 3;
    }
    tri.depth = depth;
    tri.pressure = i < pressure.size() && std::isfinite(pressure[i]) ? pressure[i] : 0;
    tri.colour = pressureColour(tri.pressure, pMax);
    pic.triangles.push_back(std::move(tri));
  }
  std::stable_sort(pic.triangles.begin(), pic.triangles.end(), [](const auto& a, const auto& b) { return a.depth < b.depth; });
  for (const PressureMapMarker& m : markers) pic.markers.push_back({uv(m.p_G), m.label});
  return pic;
}

std::string pressureMapSvg(const PressureMapPicture& pic, int width, int height) {
  double u0 = 1e300, u1 = -1e300, v0 = 1e300, v1 = -1e300;
  for (const auto& t : pic.triangles)
    for (const auto& p : t.uv) u0 = std::min(u0, p[0]), u1 = std::max(u1, p[0]), v0 = std::min(v0, p[1]), v1 = std::max(v1, p[1]);
  if (u0 > u1) u0 = 0, u1 = 1, v0 = 0, v1 = 1;
  const double left = 20, top = 34, barWidth = 110, bottom = 44;
  const double pw = width - left - barWidth - 20, ph = height - top - bottom;
  const double scale = std::min(pw / std::max(u1 - u0, 1e-9), ph / std::max(v1 - v0, 1e-9));  // px per mm, one for both axes
  const double ox = left + (pw - scale * (u1 - u0)) / 2, oy = top + (ph - scale * (v1 - v0)) / 2;
  auto X = [&](double u) { return ox + scale * (u - u0); };
  auto Y = [&](double v) { return oy + scale * (v1 - v); };

  std::ostringstream o;
  o.setf(std::ios::fixed);
  o.precision(1);
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
    << "\" font-family=\"sans-serif\" font-size=\"11\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
    << "<text x=\"" << width / 2 << "\" y=\"18\" text-anchor=\"middle\" font-size=\"13\">" << esc(pic.title) << "</text>\n";
  // One path per colour, in the drawing order of each colour's first triangle (grey, out of contact, first).
  std::vector<std::string> order;
  std::map<std::string, std::ostringstream> paths;
  for (const auto& t : pic.triangles) {
    auto [it, fresh] = paths.try_emplace(t.colour);
    if (fresh) {
      it->second.setf(std::ios::fixed);
      it->second.precision(1);
      order.push_back(t.colour);
    }
    it->second << "M" << X(t.uv[0][0]) << " " << Y(t.uv[0][1]) << "L" << X(t.uv[1][0]) << " " << Y(t.uv[1][1]) << "L" << X(t.uv[2][0]) << " "
               << Y(t.uv[2][1]) << "Z";
  }
  std::stable_partition(order.begin(), order.end(), [](const std::string& c) { return c == kNoContactColour; });
  for (const std::string& c : order)
    o << "<path fill=\"" << c << "\" stroke=\"" << c << "\" stroke-width=\"0.3\" d=\"" << paths[c].str() << "\"/>\n";
  for (const auto& m : pic.markers) {
    o << "<circle cx=\"" << X(m.uv[0]) << "\" cy=\"" << Y(m.uv[1]) << "\" r=\"4\" fill=\"none\" stroke=\"#d62728\" stroke-width=\"2\"/>"
      << "<text x=\"" << X(m.uv[0]) + 6 << "\" y=\"" << Y(m.uv[1]) - 6 << "\" fill=\"#d62728\">" << esc(m.label) << "</text>\n";
  }
  // Orientation and a 10 mm scale bar.
  const double sy = height - 16;
  o << "<line x1=\"" << left << "\" y1=\"" << sy << "\" x2=\"" << left + 10 * scale << "\" y2=\"" << sy << "\" stroke=\"black\" stroke-width=\"2\"/>"
    << "<text x=\"" << left + 10 * scale + 6 << "\" y=\"" << sy + 4 << "\">10 mm</text>\n"
    << "<text x=\"" << left + pw << "\" y=\"" << sy + 4 << "\" text-anchor=\"end\">&#8594; " << esc(pic.rightLabel) << "</text>\n"
    << "<text x=\"" << left << "\" y=\"" << top - 4 << "\">&#8593; " << esc(pic.upLabel) << "</text>\n";
  // The colour bar: kLevels bands from 0 (bottom) to pMax, ticks in MPa.
  const double bx = width - barWidth + 10, by0 = top + 10, bh = ph - 20, bw = 16;
  o.precision(2);
  for (int k = 0; k < kLevels; ++k) {
    const double p = pic.pMax * (k + 0.5) / kLevels, y = by0 + bh * (1 - (k + 1.0) / kLevels);
    o << "<rect x=\"" << bx << "\" y=\"" << y << "\" width=\"" << bw << "\" height=\"" << bh / kLevels + 0.3 << "\" fill=\""
      << pressureColour(std::max(p, 1e-300), pic.pMax) << "\"/>\n";
  }
  o << "<rect x=\"" << bx << "\" y=\"" << by0 << "\" width=\"" << bw << "\" height=\"" << bh << "\" fill=\"none\" stroke=\"black\"/>\n";
  for (int k = 0; k <= 4; ++k) {
    const double y = by0 + bh * (1 - k / 4.0);
    o << "<text x=\"" << bx + bw + 4 << "\" y=\"" << y + 4 << "\">" << pic.pMax * k / 4 / 1e6 << "</text>\n";
  }
  o << "<text x=\"" << bx << "\" y=\"" << by0 - 6 << "\">pressure [MPa]</text>\n"
    << "<rect x=\"" << bx << "\" y=\"" << by0 + bh + 8 << "\" width=\"" << bw << "\" height=\"10\" fill=\"" << kNoContactColour
    << "\"/><text x=\"" << bx + bw + 4 << "\" y=\"" << by0 + bh + 17 << "\">no contact</text>\n";
  o << "</svg>\n";
  return o.str();
}

}  // namespace kneesim
