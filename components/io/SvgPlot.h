#pragma once
// Minimal SVG line plots for reports (the knee mechanics and inverse dynamics reports): several named series over one x axis, with axes, ticks,
// grid and a legend. Non-finite points break a line. No dependencies.
#include <string>
#include <vector>

namespace kneesim::io {

struct PlotSeries {
  std::string name;
  std::vector<double> x, y;
  bool dashed = false;
  bool markers = false;  // points as dots, no line (scatter plots)
};

struct Plot {
  std::string title, xLabel, yLabel;
  std::vector<PlotSeries> series;
  // Optional shaded band (e.g. a published range): x from bandX0 to bandX1, y from bandY0 to bandY1.
  struct Band {
    double x0, x1, y0, y1;
    std::string label;
  };
  std::vector<Band> bands;
};

// Writes the plot as an SVG file (width x height pixels). Throws std::runtime_error on I/O failure.
void writeSvg(const Plot& plot, const std::string& path, int width = 640, int height = 400);
// The same SVG as text, e.g. to inline in a self-contained HTML page.
std::string svgText(const Plot& plot, int width = 640, int height = 400);

}  // namespace kneesim::io
