#include "io/SvgPlot.h"
#include "io/WholeFile.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace kneesim::io {

namespace {

const char* kColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22",
                          "#17becf", "#393b79", "#637939", "#8c6d31", "#843c39", "#7b4173", "#3182bd", "#e6550d"};

std::string esc(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '<') o += "&lt;";
    else if (c == '>') o += "&gt;";
    else if (c == '&') o += "&amp;";
    else o += c;
  }
  return o;
}

// "Nice" tick spacing for a range.
double tickStep(double span) {
  if (!(span > 0)) return 1;
  const double raw = span / 6, mag = std::pow(10.0, std::floor(std::log10(raw))), f = raw / mag;
  return (f < 1.5 ? 1 : f < 3 ? 2 : f < 7 ? 5 : 10) * mag;
}

std::string fmt(double v) {
  std::ostringstream s;
  if (std::abs(v) < 1e-12) v = 0;
  s << v;
  return s.str();
}

}  // namespace

std::string svgText(const Plot& plot, int width, int height) {
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (const auto& s : plot.series)
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i)
      if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) {
        x0 = std::min(x0, s.x[i]), x1 = std::max(x1, s.x[i]);
        y0 = std::min(y0, s.y[i]), y1 = std::max(y1, s.y[i]);
      }
  for (const auto& b : plot.bands) y0 = std::min(y0, b.y0), y1 = std::max(y1, b.y1), x0 = std::min(x0, b.x0), x1 = std::max(x1, b.x1);
  if (x0 > x1) x0 = 0, x1 = 1, y0 = 0, y1 = 1;
  if (y1 - y0 < 1e-12) y0 -= 1, y1 += 1;
  if (x1 - x0 < 1e-12) x0 -= 1, x1 += 1;
  const double ty = tickStep(y1 - y0), tx = tickStep(x1 - x0);
  y0 = std::floor(y0 / ty) * ty, y1 = std::ceil(y1 / ty) * ty;
  const int left = 70, right = 170, top = 30, bottom = 50;
  const double pw = width - left - right, ph = height - top - bottom;
  auto X = [&](double v) { return left + (v - x0) / (x1 - x0) * pw; };
  auto Y = [&](double v) { return top + (1 - (v - y0) / (y1 - y0)) * ph; };

  std::ostringstream o;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height << "\" font-family=\"sans-serif\" font-size=\"11\">\n"
    << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
    << "<text x=\"" << left + pw / 2 << "\" y=\"18\" text-anchor=\"middle\" font-size=\"13\">" << esc(plot.title) << "</text>\n";
  for (const auto& b : plot.bands)
    o << "<rect x=\"" << X(b.x0) << "\" y=\"" << Y(b.y1) << "\" width=\"" << X(b.x1) - X(b.x0) << "\" height=\"" << Y(b.y0) - Y(b.y1)
      << "\" fill=\"#2ca02c\" fill-opacity=\"0.15\"><title>" << esc(b.label) << "</title></rect>\n";
  for (double v = std::ceil(x0 / tx) * tx; v <= x1 + 1e-9 * tx; v += tx)
    o << "<line x1=\"" << X(v) << "\" y1=\"" << top << "\" x2=\"" << X(v) << "\" y2=\"" << top + ph << "\" stroke=\"#e0e0e0\"/>"
      << "<text x=\"" << X(v) << "\" y=\"" << top + ph + 15 << "\" text-anchor=\"middle\">" << fmt(v) << "</text>\n";
  for (double v = y0; v <= y1 + 1e-9 * ty; v += ty)
    o << "<line x1=\"" << left << "\" y1=\"" << Y(v) << "\" x2=\"" << left + pw << "\" y2=\"" << Y(v) << "\" stroke=\"#e0e0e0\"/>"
      << "<text x=\"" << left - 5 << "\" y=\"" << Y(v) + 4 << "\" text-anchor=\"end\">" << fmt(v) << "</text>\n";
  o << "<rect x=\"" << left << "\" y=\"" << top << "\" width=\"" << pw << "\" height=\"" << ph << "\" fill=\"none\" stroke=\"black\"/>\n"
    << "<text x=\"" << left + pw / 2 << "\" y=\"" << height - 12 << "\" text-anchor=\"middle\">" << esc(plot.xLabel) << "</text>\n"
    << "<text transform=\"translate(16," << top + ph / 2 << ") rotate(-90)\" text-anchor=\"middle\">" << esc(plot.yLabel) << "</text>\n";
  for (std::size_t k = 0; k < plot.series.size(); ++k) {
    const auto& s = plot.series[k];
    const char* colour = kColours[k % (sizeof kColours / sizeof kColours[0])];
    std::ostringstream d;
    bool pen = false;
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {
        pen = false;
        continue;
      }
      d << (pen ? " L" : " M") << X(s.x[i]) << " " << Y(s.y[i]);
      pen = true;
    }
    if (s.markers) {
      for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i)
        if (std::isfinite(s.x[i]) && std::isfinite(s.y[i]))
          o << "<circle cx=\"" << X(s.x[i]) << "\" cy=\"" << Y(s.y[i]) << "\" r=\"2.5\" fill=\"" << colour << "\"/>\n";
    } else {
      o << "<path d=\"" << d.str() << "\" fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"1.8\"" << (s.dashed ? " stroke-dasharray=\"5,3\"" : "")
        << "/>\n";
    }
    if (s.name.empty()) continue;  // unnamed series (many overlaid cases): no legend entry
    const double ly = top + 10 + 14 * static_cast<double>(k);
    o << "<line x1=\"" << left + pw + 10 << "\" y1=\"" << ly << "\" x2=\"" << left + pw + 30 << "\" y2=\"" << ly << "\" stroke=\"" << colour
      << "\" stroke-width=\"2\"" << (s.dashed ? " stroke-dasharray=\"5,3\"" : "") << "/><text x=\"" << left + pw + 35 << "\" y=\"" << ly + 4
      << "\">" << esc(s.name) << "</text>\n";
  }
  o << "</svg>\n";
  return o.str();
}

void writeSvg(const Plot& plot, const std::string& path, int width, int height) { io::writeWholeFile(path, svgText(plot, width, height)); }

}  // namespace kneesim::io
