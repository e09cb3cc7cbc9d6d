#include "CartilageMeshLoader.h"

#include "geometry/Bvh.h"
#include "geometry/CartilageThickness.h"
#include "geometry/MeshLoader.h"
#include "geometry/RayQuery.h"
#include "model/Model.h"

#include <cmath>
#include <filesystem>

namespace kneesim::contact {

namespace fs = std::filesystem;

std::string CartilageMeshLoader::meshPath(const std::string& file) const {
  if (auto* model = dynamic_cast<const Model*>(&root())) {
    const std::string found = model->findModelFile(file);
    if (!found.empty()) return found;
  }
  return file;  // not found: the caller reports it under this name
}

SimTK::Transform CartilageMeshLoader::X_BM() const {
  return frame.get().X_BF() * SimTK::Transform(bodyFixedXYZ(offsetOrientation()), toVec3(offsetTranslation()));
}

const geometry::ContactSurface& CartilageMeshLoader::surface() const {
  if (!surface_)
    throw InputError(location().str() + ": " + describe() + ": mesh_file '" + meshFile() +
                     "' was not loaded; read the model through the model loader, and fix its errors first");
  return *surface_;
}

void CartilageMeshLoader::loadSurface() {
  const std::string where = describe();  // the diagnostic carries the file and line
  const Vec3d& s = scaleFactors();
  if (s[0] != s[1] || s[1] != s[2])
    throw InputError(where + ": non-uniform scale_factors are not supported for contact meshes; use one factor for x, y and z");
  geometry::MeshLoadOptions options;
  options.read.scale = s[0];
  const std::string path = meshPath(meshFile());
  if (!fs::exists(path))
    throw InputError(where + ": mesh_file '" + meshFile() + "' not found (looked beside the model and in its Geometry folder)");
  geometry::TriangleMesh mesh;
  geometry::MeshReport report;
  try {
    mesh = geometry::loadMesh(path, options, &report);
  } catch (const std::exception& e) {
    throw InputError(where + ": " + e.what());
  }
  notes_ = report.warnings;
  notes_.insert(notes_.end(), report.info.begin(), report.info.end());
  warnings_ = report.warnings;

  std::vector<double> h;
  if (useVariableThickness()) {
    if (meshBackFile().empty()) throw InputError(where + ": use_variable_thickness is true but mesh_back_file is empty; name the bone mesh");
    geometry::TriangleMesh bone;
    try {
      bone = geometry::loadMesh(meshPath(meshBackFile()), options);
    } catch (const std::exception& e) {
      throw InputError(where + ": mesh_back_file: " + e.what());
    }
    geometry::BoneThicknessOptions t;
    t.minThickness = minThickness();
    t.maxThickness = maxThickness();
    geometry::ThicknessReport thicknessReport;
    // Rays into the bone through its BVH: one query per cartilage triangle.
    const geometry::Bvh boneBvh(bone);
    const geometry::RayHitDistance cast = [&boneBvh](const geometry::Vec3& o, const geometry::Vec3& d) -> std::optional<double> {
      geometry::Ray ray;
      ray.origin = o;
      ray.direction = d;
      ray.tMin = 0;
      const geometry::RayHit hit = boneBvh.intersect(ray, geometry::FacingFilter::Any);
      if (!hit.found()) return std::nullopt;
      return hit.t;
    };
    h = geometry::thicknessFromBone(mesh, bone, t, &thicknessReport, cast);
    notes_.insert(notes_.end(), thicknessReport.warnings.begin(), thicknessReport.warnings.end());
    warnings_.insert(warnings_.end(), thicknessReport.warnings.begin(), thicknessReport.warnings.end());
  } else if (!thicknessFile().empty()) {
    try {
      h = geometry::thicknessFromVertexValues(mesh, geometry::readVertexThickness(meshPath(thicknessFile())));
    } catch (const std::exception& e) {
      throw InputError(where + ": thickness_file: " + e.what());
    }
  } else {
    h.assign(mesh.triangles.size(), thickness());
  }
  try {
    surface_ = std::make_unique<geometry::ContactSurface>(std::move(mesh), std::move(h),
                                                          geometry::ElasticMaterial{elasticModulus(), poissonsRatio()});
  } catch (const std::exception& e) {
    throw InputError(where + ": " + e.what());
  }
}

void CartilageMeshLoader::validate(DiagnosticList& out) const {
  if (elasticModulus() <= 0) out.error(locationOf(elasticModulus), describe() + ": elastic_modulus must be > 0 Pa", "cartilage is about 5e6 Pa");
  if (poissonsRatio() <= -1 || poissonsRatio() >= 0.5)
    out.error(locationOf(poissonsRatio), describe() + ": poissons_ratio " + poissonsRatio.text() + " must be in (-1, 0.5); at 0.5 the foundation modulus is infinite",
              "cartilage is about 0.45");
  if (!useVariableThickness() && thickness() <= 0)
    out.error(locationOf(thickness), describe() + ": thickness must be > 0 m", "give the cartilage thickness in metres (3 mm = 0.003)");
  if (thickness() > 0.05)
    out.error(locationOf(thickness), describe() + ": thickness " + thickness.text() + " m is over 5 cm: is it in millimetres?", "give it in metres");
  if (minThickness() <= 0 || maxThickness() < minThickness())
    out.error(locationOf(minThickness), describe() + ": need 0 < min_thickness <= max_thickness", "e.g. 0.0005 and 0.01 m");
}

void CartilageMeshLoader::loadData(DiagnosticList& out) {
  if (surface_) return;
  DiagnosticList own;
  validate(own);
  if (own.hasErrors()) return;  // reported by validation
  try {
    loadSurface();
  } catch (const InputError& e) {
    out.error(location(), e.what());
    return;
  }
  // Accepted but worth a look (a mesh in millimetres in a metre model, repaired triangles): said, not silent.
  for (const auto& w : warnings_) out.warning(location(), describe() + ": " + w);
}

}  // namespace kneesim::contact
