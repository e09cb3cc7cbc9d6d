#include "MrModelCommand.h"

#include "ToolCommand.h"
#include "framework/Diagnostics.h"

#ifdef KNEESIM_HAVE_SEGMENTATION
#include "CartilageMeshLoader.h"
#include "ElasticFoundationContact.h"
#include "KneeGenerator.h"
#include "framework/Registry.h"
#include "framework/XmlComponentReader.h"
#include "framework/XmlComponentWriter.h"
#include "geometry/VtpWriter.h"
#include "io/WholeFile.h"
#include "model/ModelBuildContext.h"
#include "segmentation/FacingSurface.h"
#include "segmentation/KneeFrameFit.h"
#include "segmentation/LayerSplit.h"
#include "segmentation/PointsFile.h"
#include "segmentation/SegmentationTool.h"
#include "tools/ModelLoading.h"
#include "tools/ResultsDirectory.h"

#include <Eigen/Geometry>
#include <simbody/internal/MobilizedBody.h>

#include <cstdio>
#include <filesystem>
#endif

namespace kneesim::host {

#ifndef KNEESIM_HAVE_SEGMENTATION
int runMrModelCommand(HostSession&, const CommandLine&) {
  throw InputError("kneesim mr-model: this kneesim was built without imaging (KNEESIM_WITH_IMAGING=OFF or ITK missing); "
                   "install ITK (scripts/install-deps.sh) and rebuild");
}
#else

namespace fs = std::filesystem;
using segmentation::CartilageResult;

namespace {

constexpr const char* kUsage =
    "usage: kneesim mr-model SEGMENT_SETUP.xml OUT_FOLDER [--into MODEL.osim] [--femoral-mesh NAME] [--tibial-mesh NAME] "
    "[--flexion-end DEG] [--flexion-step DEG] [--passive PASSIVE_SETUP.xml]";

struct MrModelArguments {
  std::string setup, out, into, passive;
  std::string femoralMesh = "femur_condyles", tibialMesh = "tibia_plateau";  // the generated knee's names
  std::string flexionEnd, flexionStep;  // deg; "" keeps --passive's values, else 90 and 10 (the passive example's range to 90)
};

MrModelArguments parseArguments(const std::vector<std::string>& a) {
  MrModelArguments m;
  std::vector<std::string> positional;
  for (std::size_t i = 0; i < a.size(); ++i) {
    auto value = [&]() -> std::string {
      if (i + 1 >= a.size()) throw InputError(a[i] + " needs a value; " + kUsage);
      return a[++i];
    };
    if (a[i] == "--into") m.into = value();
    else if (a[i] == "--femoral-mesh") m.femoralMesh = value();
    else if (a[i] == "--tibial-mesh") m.tibialMesh = value();
    else if (a[i] == "--flexion-end") m.flexionEnd = value();
    else if (a[i] == "--flexion-step") m.flexionStep = value();
    else if (a[i] == "--passive") m.passive = value();
    else if (a[i].rfind("--", 0) == 0) throw InputError("kneesim mr-model: unknown option " + a[i] + "; " + kUsage);
    else positional.push_back(a[i]);
  }
  if (positional.size() != 2) throw InputError(kUsage);
  m.setup = positional[0], m.out = positional[1];
  return m;
}

const CartilageResult& cartilage(const segmentation::SegmentationRunResult& r, segmentation::CartilageKind kind, const std::string& setup) {
  for (const CartilageResult& c : r.cartilages)
    if (c.kind == kind) return c;
  throw InputError(setup + ": its points file has no " + std::string(segmentation::cartilageName(kind)) +
                   " key slices; mr-model needs the femoral and the tibial cartilage (add three points per key slice for both)");
}

contact::CartilageMeshLoader& contactMesh(Model& model, const std::string& name, const std::string& modelFile, const char* option) {
  std::string names;
  for (auto* m : model.descendantsOfType<contact::CartilageMeshLoader>()) {
    if (m->name() == name) return *m;
    names += (names.empty() ? "" : ", ") + m->name();
  }
  throw InputError(modelFile + ": no contact mesh named '" + name + "' (its contact meshes: " + (names.empty() ? "none" : names) +
                   "); name the one to replace with " + option + " NAME");
}

Eigen::Isometry3d toEigen(const SimTK::Transform& X) {
  Eigen::Isometry3d e = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) e.linear()(i, j) = X.R()[i][j];
    e.translation()[i] = X.p()[i];
  }
  return e;
}

// Writes the articular surface of c as a VTP in the mesh frame M [m] (p_M = X_MI p_I, p_I in mm) with its thickness
// map [m] as PointData "thickness"; returns the file name (relative to the model's Geometry folder).
std::string writeMeshInFrame(const std::string& geometryFolder, const CartilageResult& c, const Eigen::Isometry3d& X_MI_mm,
                             const std::string& frameText) {
  geometry::TriangleMesh m = c.thickness.articular;
  for (auto& v : m.vertices_B) v = X_MI_mm * v;
  std::vector<double> h(c.thickness.nearest.size());
  for (std::size_t i = 0; i < h.size(); ++i) h[i] = std::max(1e-5, c.thickness.nearest[i] * 1e-3);  // as SegmentationOutputs
  const std::string file = std::string(segmentation::cartilageName(c.kind)) + "_articular_mr.vtp";
  geometry::writeVtp((fs::path(geometryFolder) / file).string(), m, Eigen::Isometry3d::Identity(), {}, {{"thickness", &h}},
                     "kneesim mr-model: segmented " + std::string(segmentation::cartilageName(c.kind)) +
                         " articular surface [m] in " + frameText + "; thickness [m] nearest-point to the bone side");
  return file;
}

// True when d is about the contact mesh m (its element or one of its properties): a mesh mr-model replaces.
bool ofReplacedMesh(const Diagnostic& d, const contact::CartilageMeshLoader& m) {
  auto same = [&](const SourceLocation& w) { return w.known() && w.file == d.where.file && w.line == d.where.line; };
  if (same(m.location())) return true;
  for (const PropertyBase* p : m.properties())
    if (same(p->location())) return true;
  return false;
}

void setText(Component& c, const std::string& property, const std::string& text) {
  auto* p = dynamic_cast<ValuePropertyBase*>(c.findProperty(property));
  if (!p) throw InputError(c.describe() + " has no property " + property);
  const std::string problem = p->parseText(text);
  if (!problem.empty()) throw InputError(c.describe() + " property " + property + ": " + problem + " (got '" + text + "')");
  p->markSet({"<kneesim mr-model>", 0});
}

}  // namespace

int runMrModelCommand(HostSession& session, const CommandLine& cl) {
  const MrModelArguments args = parseArguments(cl.arguments);
  const ToolOptions options = toolOptions(cl);
  const fs::path out = fs::absolute(args.out);

  // 1. The segmentation, into OUT/segmentation.
  ReadResult read = XmlComponentReader(session.registry()).readFile(args.setup, "");
  if (read.diagnostics.hasErrors()) throw InputError("setup file " + args.setup + " has errors:", read.diagnostics);
  auto* tool = dynamic_cast<segmentation::SegmentationTool*>(read.root.get());
  if (!tool) throw InputError(args.setup + ": <" + read.root->sourceTag() + "> is not a <SegmentationTool> setup; " + kUsage);
  // Both cartilages before anything is segmented (the points file names them).
  const segmentation::PointsFile points = segmentation::readPointsFile(tool->resolve(tool->pointsFile()));
  for (auto kind : {segmentation::CartilageKind::Femoral, segmentation::CartilageKind::Tibial})
    if (!points.keySlices.count(kind) || points.keySlices.at(kind).empty())
      throw InputError(points.path + ": no " + std::string(segmentation::cartilageName(kind)) +
                       " key slices; mr-model needs the femoral and the tibial cartilage (add three points per key slice for both)");
  kneesim::createResultsDirectory(out.string());
  ToolOptions segmentOptions = options;
  segmentOptions.resultsDirectoryOverride = (out / "segmentation").string();
  const segmentation::SegmentationRunResult seg = tool->segment(segmentOptions);
  const CartilageResult& femoral = cartilage(seg, segmentation::CartilageKind::Femoral, args.setup);
  CartilageResult tibial = cartilage(seg, segmentation::CartilageKind::Tibial, args.setup);

  // The two layers split between their bones where they overlap (segmentation/LayerSplit.h), each against the
  // other's bone side as segmented; the segmentation's own outputs (OUT/segmentation) keep the layers as found.
  CartilageResult femoralContact = femoral;
  {
    const segmentation::LayerSplitResult f = segmentation::splitAgainstOtherBone(femoralContact.thickness, tibial.thickness.inner);
    const segmentation::LayerSplitResult t = segmentation::splitAgainstOtherBone(tibial.thickness, femoral.thickness.inner);
    char line[200];
    std::snprintf(line, sizeof line, "layers split between the bones: %zu femoral and %zu tibial articular vertices moved, up to %.2f and %.2f mm",
                  f.moved, t.moved, f.largestMove, t.largestMove);
    options.say(line);
  }
  // 2. The knee frame K in the image I.
  const segmentation::KneeFrameFit fit = segmentation::fitKneeFrame(femoral.thickness.articular);
  options.say(fit.description);
  // The tibial contact surface: the articular triangles that face the femur, within 60 deg of the knee frame's superior
  // axis (the face/side cone of ThicknessMap's radialSides); the steeper ones are the layer's sides and ends, whose
  // sideways rays graze the femoral rim and stalled the passive solve (segmentation/FacingSurface.h). The
  // segmentation's own outputs (OUT/segmentation) keep the whole articular surface.
  constexpr double kFacingCosine = 0.5;  // cos 60 deg
  {
    const Eigen::Vector3d superior_I = fit.X_IK.linear().col(1);
    segmentation::FacingSurface facing = segmentation::facingSurface(tibial.thickness.articular, tibial.thickness.nearest, superior_I, kFacingCosine);
    options.say("tibial contact surface: " + std::to_string(facing.mesh.triangles.size()) + " articular triangles facing the femur (" +
                std::to_string(facing.dropped) + " steeper than 60 deg from superior left out: the layer's sides)");
    tibial.thickness.articular = std::move(facing.mesh);
    tibial.thickness.nearest = std::move(facing.values);
  }
  const std::string assumption =
      "Registration: the image's LPS axes are taken as the subject's anatomical axes (leg along the bore, knee as scanned); the femur "
      "frame is the knee frame of the femoral condyles (segmentation/KneeFrameFit.h: origin midway between the condyle sphere centres, "
      "z along the flexion axis to the subject's right, y the image's superior made orthogonal, x anterior); the tibia is at its "
      "image pose relative to the femur at the model's default pose.";

  // 3. The model: generated (OUT/mr_knee.osim and its Geometry) or the user's, read as tools read models.
  std::string modelFile = args.into;
  if (modelFile.empty()) {
    if (tool->kneeSide() != segmentation::KneeSide::Right)
      throw InputError(args.setup + ": knee_side is left, and the generated knee is a right knee; give a left-knee model with --into MODEL.osim");
    knee::KneeGeneratorOptions generator;
    generator.modelName = "mr_knee";
    modelFile = knee::generateKnee(out.string(), generator).modelFile;
  }
  // Read leniently: the two meshes to replace may name files that are not there (lenhart2015.osim's femoral
  // cartilage is not public); every other error stops here.
  ModelLoadOptions lenient;
  lenient.lenient = true;
  LoadedModel loaded = loadModel(modelFile, session.registry(), lenient);
  if (!loaded.model) throw InputError("model " + modelFile + " could not be read:", loaded.diagnostics);
  Model& model = *loaded.model;
  contact::CartilageMeshLoader& femoralMesh = contactMesh(model, args.femoralMesh, modelFile, "--femoral-mesh");
  contact::CartilageMeshLoader& tibialMesh = contactMesh(model, args.tibialMesh, modelFile, "--tibial-mesh");
  {
    DiagnosticList remaining;
    for (const Diagnostic& d : loaded.diagnostics.all())
      if (d.severity == Severity::Error && !ofReplacedMesh(d, femoralMesh) && !ofReplacedMesh(d, tibialMesh))
        remaining.error(d.where, d.message, d.fix);
    if (remaining.hasErrors())
      throw InputError("model " + modelFile + " has " + std::to_string(remaining.count(Severity::Error)) + " error(s):", remaining);
  }
  // The contacts of the segmented surfaces fade each load out where its hit nears the target surface's rim
  // (ElasticFoundationContact's rim_fade, ContactEvaluator.h): the contact patch reaches the segmented femoral
  // surface's rim at full extension, where single tibial triangles switched 1-37 N on and off as their hits left it
  // (examples/mr_to_model/README.md, "Result").
  for (auto* f : model.descendantsOfType<contact::ElasticFoundationContact>()) {
    const contact::CartilageMeshLoader* c = f->castingMesh.getIfConnected();
    const contact::CartilageMeshLoader* t = f->targetMesh.getIfConnected();
    if (c == &tibialMesh || c == &femoralMesh || t == &tibialMesh || t == &femoralMesh) f->rimFade.set(true);
  }
  const std::string geometryFolder = (out / "Geometry").string();
  io::createFolder(geometryFolder, "the MR knee's meshes");
  // p_M = X_MB p_B; femur body F = K; tibia body T: p_T = X_TF p_F; p_K [m] = 1e-3 X_KI p_I [mm].
  Eigen::Isometry3d X_KI_mm = fit.X_IK.inverse();
  X_KI_mm.linear() *= 1e-3;
  X_KI_mm.translation() *= 1e-3;
  const Eigen::Isometry3d X_MF = toEigen(~femoralMesh.X_BM()), X_MT = toEigen(~tibialMesh.X_BM());
  const std::string femoralText = "the frame of contact mesh " + femoralMesh.name(), tibialText = "the frame of contact mesh " + tibialMesh.name();
  const std::string femoralFile = writeMeshInFrame(geometryFolder, femoralContact, X_MF * X_KI_mm, femoralText);
  // The tibial surface first at the femur's pose (X_TF = identity) so that the model builds; rewritten below at
  // the tibia's default pose.
  std::string tibialFile = writeMeshInFrame(geometryFolder, tibial, X_MT * X_KI_mm, tibialText);
  // Other contact meshes of a user's model keep their files, named absolutely (the model is written elsewhere).
  for (auto* m : model.descendantsOfType<contact::CartilageMeshLoader>()) {
    if (m == &femoralMesh || m == &tibialMesh || args.into.empty()) continue;
    for (auto* p : {&m->meshFile, &m->meshBackFile, &m->thicknessFile})
      if (!(*p)().empty() && !model.findModelFile((*p)()).empty()) p->set(fs::absolute(model.findModelFile((*p)())).string());
  }
  for (auto [mesh, file] : {std::pair{&femoralMesh, femoralFile}, std::pair{&tibialMesh, tibialFile}}) {
    mesh->meshFile.set((fs::path(geometryFolder) / file).string());
    mesh->thicknessFile.set((fs::path(geometryFolder) / file).string());  // the VTP's PointData "thickness" [m]
    mesh->useVariableThickness.set(false);
    mesh->meshBackFile.set("");
    DiagnosticList problems;
    loadTreeData(*mesh, problems);
    if (problems.hasErrors()) throw InputError("the segmented " + mesh->name() + " surface does not load:", problems);
    mesh->meshFile.set(file);  // as written in the model: relative to its Geometry folder
    mesh->thicknessFile.set(file);
  }
  // The tibia's pose in the femur at the default pose (identity in the generated knee).
  model.build(options.build);
  SimTK::State s = model.initialState();
  model.system().realize(s, SimTK::Stage::Position);
  const auto& context = model.buildContext();
  const SimTK::Transform X_GF = context.mobilizedBody(femoralMesh.baseBody()).getBodyTransform(s);
  const SimTK::Transform X_GT = context.mobilizedBody(tibialMesh.baseBody()).getBodyTransform(s);
  const Eigen::Isometry3d X_TF = toEigen(~X_GT * X_GF);
  tibialFile = writeMeshInFrame(geometryFolder, tibial, X_MT * X_TF * X_KI_mm, tibialText);
  const std::string mrModel = (out / "mr_knee.osim").string();
  char frameLine[400];
  const Eigen::Matrix3d& R = fit.X_IK.linear();
  const Eigen::Vector3d& o = fit.X_IK.translation();
  std::snprintf(frameLine, sizeof frameLine,
                "Knee frame in the image (LPS mm): origin (%.3f, %.3f, %.3f), x (%.4f, %.4f, %.4f), y (%.4f, %.4f, %.4f), z (%.4f, %.4f, %.4f).",
                o[0], o[1], o[2], R(0, 0), R(1, 0), R(2, 0), R(0, 1), R(1, 1), R(2, 1), R(0, 2), R(1, 2), R(2, 2));
  const std::string header = "Written by kneesim mr-model from " + fs::absolute(args.setup).string() + " (" + seg.geometry + ") into " +
                             (args.into.empty() ? std::string("the generated knee (models/generated_knee)") : args.into) +
                             ": contact meshes " + femoralMesh.name() + " and " + tibialMesh.name() +
                             " replaced by the segmented femoral and tibial articular surfaces with their thickness maps.\n     " +
                             assumption + "\n     " + fit.description + "\n     " + frameLine;
  XmlComponentWriter(WriteOptions{40000, header}).writeFile(mrModel, model);
  io::writeWholeFile((out / "mr_model_log.txt").string(), "# kneesim mr-model\n" + header + "\n");
  options.say("wrote " + mrModel);

  // 4. Passive flexion: the setup written beside the model, then run from that file.
  std::unique_ptr<Component> passive;
  if (!args.passive.empty()) {
    ReadResult p = XmlComponentReader(session.registry()).readFile(args.passive, "");
    if (p.diagnostics.hasErrors()) throw InputError("setup file " + args.passive + " has errors:", p.diagnostics);
    if (p.root->sourceTag() != "PassiveMechanicsTool")
      throw InputError(args.passive + ": <" + p.root->sourceTag() + "> is not a <PassiveMechanicsTool> setup");
    passive = std::move(p.root);
  } else {
    passive = session.registry().create("PassiveMechanicsTool");
    passive->setName("passive_flexion");
    // examples/passive_flexion/passive_flexion_setup.xml's settings for the generated knee, without the laxity tests.
    setText(*passive, "free_coordinates", "knee_add_r knee_rot_r knee_tx_r knee_ty_r knee_tz_r pf_flex_r pf_lift_r");
    setText(*passive, "quadriceps_force", "30");
    setText(*passive, "tibial_compression", "10");
    setText(*passive, "laxity_flexion_angles", "");
    setText(*passive, "flexion_start", "0");
    setText(*passive, "flexion_end", args.flexionEnd.empty() ? "90" : args.flexionEnd);
    setText(*passive, "flexion_step", args.flexionStep.empty() ? "10" : args.flexionStep);
  }
  if (!args.flexionEnd.empty()) setText(*passive, "flexion_end", args.flexionEnd);
  if (!args.flexionStep.empty()) setText(*passive, "flexion_step", args.flexionStep);
  setText(*passive, "model_file", "mr_knee.osim");
  setText(*passive, "results_directory", "passive_flexion");
  const std::string passiveSetup = (out / "passive_flexion_setup.xml").string();
  XmlComponentWriter(WriteOptions{40000, "Written by kneesim mr-model: passive flexion of mr_knee.osim (rerun with kneesim run)"})
      .writeFile(passiveSetup, *passive);
  ToolOptions passiveOptions = options;
  passiveOptions.resultsDirectoryOverride.clear();
  options.say("running " + passiveSetup);
  runToolSetup(passiveSetup, session.registry(), session.plugins(), passiveOptions);
  return 0;
}

#endif

}  // namespace kneesim::host
