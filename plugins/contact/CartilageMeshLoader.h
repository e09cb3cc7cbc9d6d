#pragma once
// A cartilage (or implant) contact surface fixed on a frame: the mesh, its per-triangle
// thickness and the material. Reads JAM's Smith2018ContactMesh unmodified.
//
// Thickness: uniform `thickness`; or, with use_variable_thickness, computed from the bone
// surface `mesh_back_file` by casting a ray from each triangle into the bone, clamped to
// [min_thickness, max_thickness] (misses are filled from neighbours, see
// geometry/CartilageThickness.h); or per vertex from `thickness_file`.
// The mesh is loaded and checked once, after the model is read and validated (loadData), and is
// model data that does not change from then on.
#include "geometry/ContactSurface.h"
#include "model/Frame.h"

#include <memory>

namespace kneesim::contact {

class CartilageMeshLoader : public ModelComponent {
  KNEESIM_COMPONENT(CartilageMeshLoader)
 public:
  Socket<PhysicalFrame> frame{this, "frame", "The frame the mesh is fixed in"};
  Socket<PhysicalFrame> scaleFrame{this, "scale_frame", "Frame whose scaling scales the mesh (OpenSim scale tool; not used)", false};
  Property<std::string> meshFile{this, "mesh_file", Required{}, "", "Surface mesh (.stl, .obj, .vtp, .ply), beside the model or in its Geometry folder"};
  Property<std::string> meshBackFile{this, "mesh_back_file", "", "", "Bone surface under the cartilage (for use_variable_thickness)"};
  Property<std::string> thicknessFile{this, "thickness_file", "", "", "Per-vertex thickness map [m], one value per line"};
  Property<double> elasticModulus{this, "elastic_modulus", 5.0e6, "Pa", "Young's modulus E (cartilage ~5 MPa, UHMWPE ~460 MPa)"};
  Property<double> poissonsRatio{this, "poissons_ratio", 0.45, "", "Poisson's ratio, in (-1, 0.5)"};
  Property<double> thickness{this, "thickness", 0.003, "m", "Uniform thickness"};
  Property<bool> useVariableThickness{this, "use_variable_thickness", false, "", "Thickness from mesh_back_file"};
  Property<double> minThickness{this, "min_thickness", 0.0005, "m", "Lower clamp of variable thickness"};
  Property<double> maxThickness{this, "max_thickness", 0.01, "m", "Upper clamp of variable thickness"};
  Property<Vec3d> offsetTranslation{this, "location", {0, 0, 0}, "m", "Mesh origin in the frame"};
  Property<Vec3d> offsetOrientation{this, "orientation", {0, 0, 0}, "rad", "Body-fixed X-Y-Z rotation of the mesh in the frame"};
  Property<Vec3d> scaleFactors{this, "scale_factors", {1, 1, 1}, "", "Uniform scale of the mesh file's coordinates (0.001 for mm)"};
  IgnoredProperty appearance{this, "Appearance", "display only"};
  IgnoredProperty displayPreference{this, "display_preference", "display only"};

  // The surface loadData() loaded. Throws InputError if it was not loaded (the model was not read
  // through the XML reader, or had errors).
  const geometry::ContactSurface& surface() const;
  // Pose of the mesh frame M in its frame's base body B.
  SimTK::Transform X_BM() const;
  const PhysicalFrame& baseBody() const { return frame.get().baseFrame(); }
  std::string meshPath(const std::string& file) const;
  void validate(DiagnosticList& out) const override;
  // Loads the mesh, its thickness and material once its properties are valid; a file that cannot
  // be read is an error naming it.
  void loadData(DiagnosticList& out) override;
  // What loading found (thickness statistics, open boundary); empty before loading.
  const std::vector<std::string>& loadNotes() const { return notes_; }

 private:
  // Loads the surface; throws InputError naming the mesh file and the fix.
  void loadSurface();
  std::unique_ptr<geometry::ContactSurface> surface_;
  std::vector<std::string> notes_;
  std::vector<std::string> warnings_;  // the notes a user must see (units, repairs); loadData reports them
};

}  // namespace kneesim::contact
