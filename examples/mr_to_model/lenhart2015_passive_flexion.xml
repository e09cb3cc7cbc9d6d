<?xml version="1.0" encoding="UTF-8"?>
<!-- Passive flexion of Lenhart et al. 2015's model (../shared/data/lenhart2015) with the MR-segmented cartilage, for
     kneesim mr-model ... --into lenhart2015.osim --passive this file (README.md; mr-model replaces model_file and
     results_directory). The model's names: its knee_r joint's six coordinates (flexion prescribed, the other five
     settled), its patellofemoral joint pf_r's six (all settled), the tibial and femoral contact meshes' bodies, and
     the patella. The loads are the generated knee's example (examples/passive_flexion): 30 N of quadriceps tone on
     the patella and 10 N of tibial compression, which make the unloaded knee well posed; the model's muscles are
     left at zero activation. -->
<OpenSimDocument Version="40000">
  <PassiveMechanicsTool name="passive_flexion">
    <model_file>mr_knee.osim</model_file>
    <results_directory>passive_flexion</results_directory>
    <flexion_coordinate>knee_flex_r</flexion_coordinate>
    <free_coordinates>knee_add_r knee_rot_r knee_tx_r knee_ty_r knee_tz_r pf_flex_r pf_rot_r pf_tilt_r pf_tx_r pf_ty_r pf_tz_r</free_coordinates>
    <flexion_start>0</flexion_start>
    <flexion_end>30</flexion_end>
    <flexion_step>10</flexion_step>
    <tibia_body>tibia_proximal_r</tibia_body>
    <femur_body>femur_distal_r</femur_body>
    <patella_body>patella_r</patella_body>
    <quadriceps_force>30</quadriceps_force>
    <tibial_compression>10</tibial_compression>
    <laxity_flexion_angles></laxity_flexion_angles>
    <force_tolerance>0.01</force_tolerance>
    <moment_tolerance>0.001</moment_tolerance>
  </PassiveMechanicsTool>
</OpenSimDocument>
