#include "tools/CartilageFromBoneTool.h"

#include "framework/InputFiles.h"
#include "framework/PropertyValue.h"
#include "framework/Registry.h"
#include "framework/XmlComponentReader.h"
#include "framework/XmlComponentWriter.h"
#include "geometry/CartilageFromBone.h"
#include "geometry/CartilageThickness.h"
#include "geometry/MeshLoader.h"
#include "geometry/StlWriter.h"
#include "geometry/VtpWriter.h"
#include "io/WholeFile.h"
#include "model/Model.h"
#include "tools/ModelLoading.h"
#include "tools/ResultsDirectory.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numeric>
#include <sstream>

namespace kneesim {

namespace fs = std::filesystem;

void CartilageFromBoneTool::validate(DiagnosticList& out) const {
  if (!(thickness() > 0) || !std::isfinite(thickness()) || thickness() > 0.02)
    out.error(locationOf(thickness), describe() + ": thickness " + std::to_string(thickness()) + " m is not a cartilage thickness",
              "give it in metres, in (0, 0.02]: knee cartilage is 1-6 mm (0.003 for 3 mm)");
  if (!(rimFraction() > 0) || rimFraction() > 1)
    out.error(locationOf(rimFraction), describe() + ": rim_fraction must be in (0, 1]", "0.5 is the measured taper; 1 gives a uniform map");
  if (!(taperWidth() >= 0) || !std::isfinite(taperWidth()) || taperWidth() > 0.05)
    out.error(locationOf(taperWidth), describe() + ": taper_width must be in [0, 0.05] m", "give it in metres (0.005 for 5 mm)");
  if (modelFile().empty() != contactMesh().empty())
    out.error(locationOf(modelFile().empty() ? contactMesh : modelFile), describe() + ": model_file and contact_mesh go together",
              "name the model and the contact mesh that gets the new cartilage, or neither");
}

namespace {

// The mesh_file properties of the components named `name` (the contact mesh, and a display mesh of the same name
// as lenhart2015.osim has: both get the new surface); `names` lists every component with a mesh_file.
std::vector<ValuePropertyBase*> meshFilesOf(Component& root, const std::string& name, std::vector<std::string>& names) {
  std::vector<ValuePropertyBase*> found;
  root.forEach([&](Component& c) {
    auto* mesh = dynamic_cast<ValuePropertyBase*>(c.findProperty("mesh_file"));
    if (!mesh || c.name().empty()) return;
    names.push_back(c.name());
    if (c.name() == name) found.push_back(mesh);
  });
  return found;
}

std::string modelWithNewMesh(const CartilageFromBoneTool& tool, const Registry& registry, const fs::path& results, const std::string& meshName) {
  const std::string source = tool.resolve(tool.modelFile());
  XmlComponentReader reader(registry);
  ReadResult read = reader.readFile(source, "Model");  // its missing cartilage mesh is an error here: the reason to run
  auto* model = dynamic_cast<Model*>(read.root.get());
  if (!model) throw InputError("model " + source + " could not be read:", read.diagnostics);
  // Inputs first re-pointed from the results folder, then the new mesh, which lies beside the written model.
  rebaseInputFiles(*model, [model](const std::string& f) { return model->findModelFile(f); }, results);
  std::vector<std::string> names;
  const std::vector<ValuePropertyBase*> meshes = meshFilesOf(*model, tool.contactMesh(), names);
  if (meshes.empty()) {
    std::string list;
    for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
    throw InputError(tool.locationOf(tool.contactMesh).str() + ": " + source + " has no contact mesh named '" + tool.contactMesh() +
                     "'; its components with a mesh_file: " + (list.empty() ? "none" : list));
  }
  for (ValuePropertyBase* mesh : meshes) {
    mesh->parseText(meshName);
    mesh->markSet(mesh->location());
  }
  const std::string written = (results / fs::path(source).filename()).string();
  XmlComponentWriter({read.documentVersion, "written by KneeSim's CartilageFromBoneTool from " + source + ": " + tool.contactMesh() +
                                                "'s mesh_file is " + meshName})
      .writeFile(written, *model);
  // Proof that it reads: every error of the copy, with its file and line.
  loadModel(written, registry);
  return written;
}

}  // namespace

CartilageFromBoneResult CartilageFromBoneTool::grow(const Registry& registry, const ToolOptions& options) const {
  const std::string bonePath = resolve(boneMeshFile());
  geometry::TriangleMesh bone;
  try {
    bone = geometry::loadMesh(bonePath);
  } catch (const std::exception& e) {
    throw InputError(locationOf(boneMeshFile).str() + ": " + e.what());
  }
  std::vector<double> h;
  if (!thicknessMapFile().empty()) {
    try {
      h = geometry::readVertexThickness(resolve(thicknessMapFile()));
    } catch (const std::exception& e) {
      throw InputError(locationOf(thicknessMapFile).str() + ": " + e.what());
    }
    if (h.size() != bone.vertices_B.size())
      throw InputError(locationOf(thicknessMapFile).str() + ": " + thicknessMapFile() + " has " + std::to_string(h.size()) + " values, " + bonePath +
                       " has " + std::to_string(bone.vertices_B.size()) + " vertices: give one thickness per vertex of the bone mesh, in its order");
  } else {
    h = geometry::taperedThickness(geometry::distanceFromBorder(bone), {thickness(), rimFraction() * thickness(), taperWidth()});
  }
  geometry::TriangleMesh cartilage;
  try {
    cartilage = geometry::grownCartilage(bone, h, flipNormals());
  } catch (const std::invalid_argument& e) {
    throw InputError(locationOf(thicknessMapFile().empty() ? static_cast<const PropertyBase&>(thickness) : thicknessMapFile).str() + ": " + e.what());
  }

  const std::string name = !cartilageName().empty() ? cartilageName() : !this->name().empty() ? this->name() : "cartilage";
  const fs::path results = resolve(options.resultsDirectoryOverride.empty() ? resultsDirectory() : options.resultsDirectoryOverride);
  createResultsDirectory(results.string());
  CartilageFromBoneResult r;
  r.meshFile = (results / (name + ".stl")).string();
  r.vtpFile = (results / (name + ".vtp")).string();
  r.thicknessFile = (results / (name + "_thickness.txt")).string();
  r.vertices = cartilage.vertices_B.size();
  r.triangles = cartilage.triangles.size();
  r.minThickness = *std::min_element(h.begin(), h.end());
  r.maxThickness = *std::max_element(h.begin(), h.end());
  r.meanThickness = std::accumulate(h.begin(), h.end(), 0.0) / static_cast<double>(h.size());

  const std::string origin = "grown on " + bonePath + " by KneeSim's CartilageFromBoneTool";
  geometry::writeBinaryStl(r.meshFile, cartilage, origin.substr(0, 79));
  std::vector<double> hMm(h.size());
  std::transform(h.begin(), h.end(), hMm.begin(), [](double x) { return 1e3 * x; });
  geometry::writeVtp(r.vtpFile, cartilage, Eigen::Isometry3d::Identity(), {}, {{"thickness", &h}, {"thickness_mm", &hMm}},
                     origin + "; thickness [m] per vertex");
  std::ostringstream map;
  map.precision(17);
  map << "# thickness [m] per vertex of " << name << ".stl (" << origin << ")\n";
  for (double x : h) map << x << "\n";
  io::writeWholeFile(r.thicknessFile, map.str());
  if (!modelFile().empty()) r.modelFile = modelWithNewMesh(*this, registry, results, name + ".stl");
  std::ostringstream done;
  done.precision(3);
  done << "cartilage " << name << ": " << r.triangles << " triangles, thickness " << 1e3 * r.minThickness << "-" << 1e3 * r.maxThickness
       << " mm (mean " << 1e3 * r.meanThickness << "); " << r.meshFile << (r.modelFile.empty() ? "" : "; model " + r.modelFile);
  options.say(done.str());
  return r;
}

void CartilageFromBoneTool::run(Registry& registry, PluginLoader&, const ToolOptions& options) { grow(registry, options); }

void registerCartilageFromBoneTypes(Registry& registry) {
  registry.add<CartilageFromBoneTool>("Cartilage surface grown on a subchondral-bone patch, with its thickness map (and a model that uses it)");
}

}  // namespace kneesim
