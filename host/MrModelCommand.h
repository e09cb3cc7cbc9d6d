#pragma once
// kneesim mr-model SEGMENT_SETUP.xml OUT_FOLDER [--into MODEL.osim] [--femoral-mesh NAME] [--tibial-mesh NAME]
//                  [--flexion-end DEG] [--flexion-step DEG] [--passive PASSIVE_SETUP.xml]
// From an MR image to a simulated knee (issue 18 point 5):
//   1. runs the <SegmentationTool> setup into OUT_FOLDER/segmentation (its key-slice points must cover the femoral
//      and the tibial cartilage);
//   2. finds the knee frame in the image from the femoral condyles (segmentation/KneeFrameFit.h: its assumption, the
//      image's LPS axes are the subject's anatomical axes, is stated in the model's header and mr_model_log.txt);
//   3. the model: the generated knee (models/generated_knee: its bodies, joints and ligaments, its analytic trochlea
//      and patella) or, with --into, the user's model; its femoral and tibial contact meshes (femur_condyles and
//      tibia_plateau, or the names given) replaced by the segmented articular surfaces with their thickness maps
//      (VTP PointData "thickness", read by CartilageMeshLoader), placed in the meshes' frames: the femoral surface by
//      the knee frame (the femur body's frame taken as the knee frame), the tibial one at the image's pose relative to
//      the femur taken as the model's default pose; written as OUT_FOLDER/mr_knee.osim and OUT_FOLDER/Geometry/;
//   4. writes OUT_FOLDER/passive_flexion_setup.xml (a PassiveMechanicsTool: the generated knee's example settings,
//      flexion 0 to --flexion-end in --flexion-step, no laxity tests; or --passive's setup with its model and results
//      folder replaced) and runs it (results in OUT_FOLDER/passive_flexion).
#include "HostSession.h"

namespace kneesim::host {

int runMrModelCommand(HostSession& session, const CommandLine& cl);

}  // namespace kneesim::host
