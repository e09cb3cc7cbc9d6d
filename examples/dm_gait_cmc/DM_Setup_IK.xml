<?xml version="1.0" encoding="UTF-8"?>
<!-- Inverse kinematics of one Grand Challenge DM gait trial: the desired kinematics of the knee's computed muscle
     control (run_trial.sh fills in the @...@ fields; the result is OUT_FOLDER/TRIAL_NAME_Setup_IK.xml).
     Markers: DM.osim's own 64 markers, named as the Grand Challenge .trc files name them. Every one is tracked with
     weight 1: the data set gives no IK setup or weights, and OpenSim's default weight is 1. A frame where a marker
     is unseen (0 0 0 or blank cells, as capture software writes a gap) is solved without it, so trials with other
     gaps need no other list. A marker marked "optional" is a static-trial landmark (medial/lateral knee and ankle,
     medial elbow, front and back of the shoulder) that a walking trial may not carry at all: run_trial.sh drops its
     task when the .trc has no such column and stops, naming them, when any other marker is missing.
     The patella markers (R_Patella, L_Patella) are not used: with the patellofemoral coordinates held (below) the
     patella is fixed to the femur at its default pose, while the skin over it slides with the knee's flexion; its
     marker would then pull the femur towards where the real patella is (tens of mm at 60 deg of flexion in swing).
     Knee: the 6-dof knee's secondary coordinates (adduction, rotation, translations) and the patellae's are held at
     DM.osim's defaults (locked_coordinates): skin markers cannot resolve millimetre translations, and the thesis
     (5-2-5) held knee adduction at its measured alignment and the other secondary motion as functions of flexion in
     IK, then set them free in CMC, where run_trial.sh lets them evolve from the contact and ligament loads.
     time_range: the cycle with a margin at each end (run_trial.sh: 0.05 s, 6 frames at 120 Hz) so that the
     CMC's low-pass filter and splines of the result have data beyond the cycle's ends. -->
<OpenSimDocument Version="40000">
  <InverseKinematicsTool name="@NAME@">
    <model_file>@MODEL@</model_file>
    <!-- Infinity: constraints exact (DM.osim has none; OpenSim's default) -->
    <constraint_weight>Infinity</constraint_weight>
    <!-- 1e-5: OpenSim's default assembler accuracy -->
    <accuracy>1e-5</accuracy>
    <IKTaskSet name="@NAME@_markers">
      <objects>
        <IKMarkerTask name="Sacral"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="R_Asis"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="R_Psis"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="L_Asis"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="L_Psis"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="Sternum"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="Xiphoid"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="Thoracic"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="Lumbar"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="Neck"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="R_Shoulder"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="R_ShoulderAnterior"><apply>true</apply><weight>1</weight></IKMarkerTask>  <!-- optional -->
        <IKMarkerTask name="R_ShoulderPosterior"><apply>true</apply><weight>1</weight></IKMarkerTask>  <!-- optional -->
        <IKMarkerTask name="L_Shoulder"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="L_ShoulderAnterior"><apply>true</apply><weight>1</weight></IKMarkerTask>  <!-- optional -->
        <IKMarkerTask name="L_ShoulderPosterior"><apply>true</apply><weight>1</weight></IKMarkerTask>  <!-- optional -->
        <IKMarkerTask name="R_Elbow"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="R_ElbowMedial"><apply>true</apply><weight>1</weight></IKMarkerTask>  <!-- optional -->
        <IKMarkerTask name="R_Wrist"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="R_Ulna"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="R_Radius"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="L_Elbow"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="L_ElbowMedial"><apply>true</apply><weight>1</weight></IKMarkerTask>  <!-- optional -->
        <IKMarkerTask name="L_Wrist"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="L_Ulna"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="L_Radius"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="R_Knee_Lateral"><apply>true</apply><weight>1</weight></IKMarkerTask>  <!-- optional -->
        <IKMarkerTask name="R_Knee_Medial"><apply>true</apply><weight>1</weight></IKMarkerTask>  <!-- optional -->
        <IKMarkerTask name="R_Thigh_Superior"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="R_Thigh_Inferior"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="R_Thigh_Lateral"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="R_Ankle_Lateral"><apply>true</apply><weight>1</weight></IKMarkerTask>  <!-- optional -->
        <IKMarkerTask name="RankleMedial"><apply>true</apply><weight>1</weight></IKMarkerTask>  <!-- optional -->
        <IKMarkerTask name="R_Shank_Superior"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="R_Shank_Inferior"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="R_Shank_Lateral"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="R_Patella"><apply>false</apply><weight>0</weight></IKMarkerTask>  <!-- patella: see above -->
        <IKMarkerTask name="R_Toe"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="R_ToeMedial"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="R_ToeLateral"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="R_Midfoot_Medial"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="R_Midfoot_Lateral"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="R_Midfoot_Superior"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="R_Heel"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="R_Hindfoot"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="L_Knee_Lateral"><apply>true</apply><weight>1</weight></IKMarkerTask>  <!-- optional -->
        <IKMarkerTask name="L_Knee_Medial"><apply>true</apply><weight>1</weight></IKMarkerTask>  <!-- optional -->
        <IKMarkerTask name="L_Thigh_Superior"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="L_Thigh_Inferior"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="L_Thigh_Lateral"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="L_Ankle_Lateral"><apply>true</apply><weight>1</weight></IKMarkerTask>  <!-- optional -->
        <IKMarkerTask name="L_Ankle_Medial"><apply>true</apply><weight>1</weight></IKMarkerTask>  <!-- optional -->
        <IKMarkerTask name="L_Shank_Superior"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="L_Shank_Inferior"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="L_Shank_Lateral"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="L_Patella"><apply>false</apply><weight>0</weight></IKMarkerTask>  <!-- patella: see above -->
        <IKMarkerTask name="L_Toe"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="L_ToeMedial"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="L_ToeLateral"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="L_Midfoot_Medial"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="L_Midfoot_Lateral"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="L_Midfoot_Superior"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="L_Heel"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="L_Hindfoot"><apply>true</apply><weight>1</weight></IKMarkerTask>
      </objects>
      <groups />
    </IKTaskSet>
    <marker_file>@TRC@</marker_file>
    <time_range>@IK_T0@ @IK_TF@</time_range>
    <report_errors>true</report_errors>
    <output_motion_file>@NAME@_ik.mot</output_motion_file>
    <results_directory>@OUT@</results_directory>
    <locked_coordinates>knee_add_r knee_rot_r knee_tx_r knee_ty_r knee_tz_r pf_flex_r pf_rot_r pf_tilt_r pf_tx_r pf_ty_r pf_tz_r pf_l_r3 pf_l_tx pf_l_ty</locked_coordinates>
  </InverseKinematicsTool>
</OpenSimDocument>
