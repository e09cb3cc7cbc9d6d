#include "geometry/VtpWriter.h"

#include "io/WholeFile.h"

#include <cstdio>
#include <stdexcept>
#include <string>

namespace kneesim::geometry {

namespace {

// Text without numbers, appended as it is (no format: some compilers reject a non-literal format with no arguments,
// -Wformat-security).
void appendf(std::string& out, const char* text) { out += text; }

// printf into a growing text (the file is written whole at the end).
template <class... Args>
void appendf(std::string& out, const char* format, Args... args) {
  char buffer[256];
  const int n = std::snprintf(buffer, sizeof buffer, format, args...);
  if (n < 0) throw std::runtime_error("writeVtp: cannot format a number");
  if (static_cast<std::size_t>(n) < sizeof buffer) {
    out.append(buffer, static_cast<std::size_t>(n));
    return;
  }
  std::string big(static_cast<std::size_t>(n) + 1, '\0');
  std::snprintf(big.data(), big.size(), format, args...);
  out.append(big.data(), static_cast<std::size_t>(n));
}

}  // namespace

void writeVtp(const std::string& path, const TriangleMesh& mesh, const Eigen::Isometry3d& X_GB,
              const std::vector<CellArray>& cells) {
  writeVtp(path, mesh, X_GB, cells, {}, "");
}

void writeVtp(const std::string& path, const TriangleMesh& mesh, const Eigen::Isometry3d& X_GB, const std::vector<CellArray>& cells,
              const std::vector<PointArray>& points, const std::string& comment) {
  std::string text;
  std::string& f = text;
  appendf(f, "<?xml version=\"1.0\"?>\n");
  if (!comment.empty()) {
    std::string c = comment;
    for (std::size_t at = c.find("--"); at != std::string::npos; at = c.find("--", at)) c.replace(at, 2, "- -");
    f += "<!-- " + c + " -->\n";
  }
  appendf(f, "<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n<PolyData>\n");
  appendf(f, "<Piece NumberOfPoints=\"%zu\" NumberOfPolys=\"%zu\">\n", mesh.vertices_B.size(), mesh.triangles.size());
  appendf(f, "<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n");
  for (const Vec3& v : mesh.vertices_B) {
    const Vec3 p = X_GB * v;
    appendf(f, "%.9g %.9g %.9g\n", p[0], p[1], p[2]);
  }
  appendf(f, "</DataArray></Points>\n<Polys><DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">\n");
  for (const Tri& t : mesh.triangles) appendf(f, "%d %d %d\n", t[0], t[1], t[2]);
  appendf(f, "</DataArray>\n<DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">\n");
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) appendf(f, "%zu\n", 3 * (i + 1));
  appendf(f, "</DataArray></Polys>\n");
  if (!points.empty()) {
    appendf(f, "<PointData Scalars=\"%s\">\n", points.front().name.c_str());
    for (const PointArray& p : points) {
      if (!p.values || p.values->size() != mesh.vertices_B.size())
        throw std::invalid_argument("writeVtp: point array '" + p.name + "' needs one value per vertex");
      appendf(f, "<DataArray type=\"Float64\" Name=\"%s\" format=\"ascii\">\n", p.name.c_str());
      for (double v : *p.values) appendf(f, "%.9g\n", v);
      appendf(f, "</DataArray>\n");
    }
    appendf(f, "</PointData>\n");
  }
  if (!cells.empty()) {
    appendf(f, "<CellData Scalars=\"%s\">\n", cells.front().name.c_str());
    for (const CellArray& c : cells) {
      if (!c.values || c.values->size() != mesh.triangles.size())
        throw std::invalid_argument("writeVtp: cell array '" + c.name + "' needs one value per triangle");
      appendf(f, "<DataArray type=\"Float64\" Name=\"%s\" format=\"ascii\">\n", c.name.c_str());
      for (double v : *c.values) appendf(f, "%.9g\n", v);
      appendf(f, "</DataArray>\n");
    }
    appendf(f, "</CellData>\n");
  }
  appendf(f, "</Piece>\n</PolyData>\n</VTKFile>\n");
  io::writeWholeFile(path, text);
}

void PvdSeries::add(double time, const std::string& file) {
  entries_.emplace_back(time, file);
  write();
}

void PvdSeries::write() const {
  std::string text;
  appendf(text, "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n");
  for (const auto& [t, file] : entries_)
    appendf(text, "  <DataSet timestep=\"%.9g\" part=\"0\" file=\"%s\"/>\n", t, file.c_str());
  appendf(text, "</Collection>\n</VTKFile>\n");
  io::writeWholeFile(path_, text);
}

}  // namespace kneesim::geometry
