#include "geometry/VtpWriter.h"

#include <cstdio>
#include <stdexcept>

namespace kneesim::geometry {

namespace {
struct File {
  std::FILE* f;
  explicit File(const std::string& path) : f(std::fopen(path.c_str(), "w")) {
    if (!f) throw std::runtime_error("cannot write " + path + " (does the folder exist and is it writable?)");
  }
  ~File() { std::fclose(f); }
};
}  // namespace

void writeVtp(const std::string& path, const TriangleMesh& mesh, const Eigen::Isometry3d& X_GB,
              const std::vector<CellArray>& cells) {
  File out(path);
  std::FILE* f = out.f;
  std::fprintf(f, "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n<PolyData>\n");
  std::fprintf(f, "<Piece NumberOfPoints=\"%zu\" NumberOfPolys=\"%zu\">\n", mesh.vertices_B.size(), mesh.triangles.size());
  std::fprintf(f, "<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n");
  for (const Vec3& v : mesh.vertices_B) {
    const Vec3 p = X_GB * v;
    std::fprintf(f, "%.9g %.9g %.9g\n", p[0], p[1], p[2]);
  }
  std::fprintf(f, "</DataArray></Points>\n<Polys><DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">\n");
  for (const Tri& t : mesh.triangles) std::fprintf(f, "%d %d %d\n", t[0], t[1], t[2]);
  std::fprintf(f, "</DataArray>\n<DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">\n");
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) std::fprintf(f, "%zu\n", 3 * (i + 1));
  std::fprintf(f, "</DataArray></Polys>\n");
  if (!cells.empty()) {
    std::fprintf(f, "<CellData Scalars=\"%s\">\n", cells.front().name.c_str());
    for (const CellArray& c : cells) {
      if (!c.values || c.values->size() != mesh.triangles.size())
        throw std::invalid_argument("writeVtp: cell array '" + c.name + "' needs one value per triangle");
      std::fprintf(f, "<DataArray type=\"Float64\" Name=\"%s\" format=\"ascii\">\n", c.name.c_str());
      for (double v : *c.values) std::fprintf(f, "%.9g\n", v);
      std::fprintf(f, "</DataArray>\n");
    }
    std::fprintf(f, "</CellData>\n");
  }
  std::fprintf(f, "</Piece>\n</PolyData>\n</VTKFile>\n");
  if (std::ferror(f)) throw std::runtime_error("error while writing " + path + " (disk full?)");
}

void PvdSeries::add(double time, const std::string& file) {
  entries_.emplace_back(time, file);
  write();
}

void PvdSeries::write() const {
  File out(path_);
  std::fprintf(out.f, "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n");
  for (const auto& [t, file] : entries_)
    std::fprintf(out.f, "  <DataSet timestep=\"%.9g\" part=\"0\" file=\"%s\"/>\n", t, file.c_str());
  std::fprintf(out.f, "</Collection>\n</VTKFile>\n");
}

}  // namespace kneesim::geometry
