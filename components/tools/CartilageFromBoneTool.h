#pragma once
// <CartilageFromBoneTool>: an articular cartilage surface grown on a subchondral-bone patch (the method of
// geometry/CartilageFromBone.h), for models whose cartilage mesh is not available — Lenhart et al. 2015 gives
// the femur's subchondral bone but not its cartilage. Run by `kneesim run SETUP.xml`, or
//   kneesim tool CartilageFromBoneTool bone_mesh_file=BONE.stl [thickness=0.003] [model_file=M.osim contact_mesh=NAME]
//
//   <CartilageFromBoneTool name="lenhart_femur">
//     <bone_mesh_file>Geometry/lenhart2015-R-femur-subchondral-bone.stl</bone_mesh_file>
//     <thickness>0.003</thickness>
//     <model_file>lenhart2015.osim</model_file>        optional: a copy of it that uses the new mesh
//     <contact_mesh>femur_cartilage</contact_mesh>
//   </CartilageFromBoneTool>
//
// Writes into results_directory: NAME.stl (the cartilage surface, metres, the bone's frame), NAME.vtp (with
// the point arrays thickness [m] and thickness_mm, which CartilageMeshLoader and ParaView read), and
// NAME_thickness.txt (one value [m] per vertex, for a contact mesh's thickness_file). With model_file, also
// MODEL.osim: the model with contact_mesh's mesh_file set to NAME.stl and its other input files re-pointed
// from results_directory, loaded once more to prove that it reads without error.
#include "tools/Tool.h"

namespace kneesim {

struct CartilageFromBoneResult {
  std::string meshFile, vtpFile, thicknessFile, modelFile;  // modelFile empty without model_file
  std::size_t vertices = 0, triangles = 0;
  double minThickness = 0, meanThickness = 0, maxThickness = 0;  // [m]
};

class CartilageFromBoneTool : public Tool {
  KNEESIM_COMPONENT(CartilageFromBoneTool)
 public:
  Property<std::string> boneMeshFile{this, "bone_mesh_file", Required{}, "",
                                     "Open subchondral-bone patch (.stl, .obj, .ply, .vtp, metres), winding out of the bone"};
  Property<double> thickness{this, "thickness", 0.003, "m",
                             "Interior thickness (3 mm: what lenhart2015.osim gives each cartilage mesh)"};
  Property<double> rimFraction{this, "rim_fraction", 0.5, "",
                               "Thickness at the patch's border over the interior's (0.5: Lenhart 2015's tibial cartilage, CartilageFromBone.h)"};
  Property<double> taperWidth{this, "taper_width", 0.005, "m",
                              "Distance from the border over which the thickness rises to the interior's (5 mm: measured as rim_fraction)"};
  Property<std::string> thicknessMapFile{this, "thickness_map_file", "", "",
                                         "Per-vertex thickness [m] of the bone mesh instead of the taper (CartilageThickness.h formats)"};
  Property<bool> flipNormals{this, "flip_normals", false, "", "Grow against the mesh's winding (a patch wound into the bone)"};
  Property<std::string> cartilageName{this, "cartilage_name", "", "", "Stem of the output files (default: the tool's name, else 'cartilage')"};
  Property<std::string> modelFile{this, "model_file", "", "", "A model to copy with contact_mesh's mesh_file set to the new mesh"};
  Property<std::string> contactMesh{this, "contact_mesh", "", "", "Name of the model's contact mesh (a component with a mesh_file) that gets the new mesh"};
  Property<std::string> resultsDirectory{this, "results_directory", "ResultsCartilage", "", "Output folder, relative to the setup file"};

  void validate(DiagnosticList& out) const override;
  void run(Registry& registry, PluginLoader& plugins, const ToolOptions& options) override;
  // run() with the result (for tests).
  CartilageFromBoneResult grow(const Registry& registry, const ToolOptions& options) const;
  // Where a property was given (its file:line), else where the tool was.
};

void registerCartilageFromBoneTypes(Registry& registry);

}  // namespace kneesim
