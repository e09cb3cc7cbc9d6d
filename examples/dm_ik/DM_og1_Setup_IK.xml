<?xml version="1.0" encoding="UTF-8"?>
<!-- Desired kinematics of the Grand Challenge DM overground gait trial og1 (real data in ../shared/data, not part
     of this project), for the knee's computed muscle control: inverse kinematics of DM_ngait_og1_new.trc.
     Markers: DM.osim's own marker set, whose 64 names are those of the .trc (DM_markers.xml names most of its
     markers with dots, R.Asis, where the .trc has R_Asis; it can be added with marker_set_file, see README.md).
     The data set gives no IK setup: every marker of the .trc that the model has is tracked with weight 1,
     except the 14 static-trial markers (knees, ankles, medial elbows, front and back of the shoulders) that the
     trial has as 0 0 0 in every frame (apply false); L_Thigh_Superior, L_Thigh_Lateral and L_Hindfoot have gaps
     (0 0 0 in 269, 42 and 69 of 381 frames), where KneeSim leaves them out of the frame;
     the .trc's Oglobal, Xglobal, Yglobal and Zglobal (lab axes) are in no marker set of the model.
     The 6-dof knee's secondary coordinates (adduction, rotation, translations) and the patellae's are held
     at their defaults (locked_coordinates): markers on the skin cannot resolve them.
     Run: kneesim run examples/dm_ik/DM_og1_Setup_IK.xml, with the option results-dir OUT and, until the muscles
     are merged, skip-type Millard2012EquilibriumMuscle (README.md beside this file has the command line). -->
<OpenSimDocument Version="40000">
  <InverseKinematicsTool name="DM_og1">
    <model_file>../../../shared/data/tka-grand-challenge-DM/DM.osim</model_file>
    <constraint_weight>Infinity</constraint_weight>
    <accuracy>1e-5</accuracy>
    <IKTaskSet name="og1">
      <objects>
        <IKMarkerTask name="Sternum"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="Neck"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="R_Shoulder"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="L_Shoulder"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="Xiphoid"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="Thoracic"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="R_Asis"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="L_Asis"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="R_Psis"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="L_Psis"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="Lumbar"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="R_Elbow"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="R_ElbowMedial"><apply>false</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="R_ShoulderAnterior"><apply>false</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="R_ShoulderPosterior"><apply>false</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="R_Wrist"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="R_Radius"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="R_Ulna"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="L_Elbow"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="L_ElbowMedial"><apply>false</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="L_ShoulderAnterior"><apply>false</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="L_ShoulderPosterior"><apply>false</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="L_Wrist"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="L_Ulna"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="L_Radius"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="L_Thigh_Superior"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="L_Thigh_Inferior"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="L_Thigh_Lateral"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="L_Knee_Lateral"><apply>false</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="L_Knee_Medial"><apply>false</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="L_Patella"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="L_Shank_Superior"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="L_Shank_Inferior"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="L_Shank_Lateral"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="L_Ankle_Lateral"><apply>false</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="L_Ankle_Medial"><apply>false</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="R_Thigh_Superior"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="R_Thigh_Inferior"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="R_Thigh_Lateral"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="R_Knee_Lateral"><apply>false</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="R_Knee_Medial"><apply>false</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="R_Patella"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="R_Shank_Superior"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="R_Shank_Inferior"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="R_Shank_Lateral"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="R_Ankle_Lateral"><apply>false</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="RankleMedial"><apply>false</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="R_Heel"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="R_Toe"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="R_Midfoot_Medial"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="R_Midfoot_Lateral"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="R_Hindfoot"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="R_Midfoot_Superior"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="R_ToeMedial"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="R_ToeLateral"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="L_Heel"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="L_Toe"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="L_Midfoot_Medial"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="L_Midfoot_Lateral"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="L_Hindfoot"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="L_Midfoot_Superior"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="L_ToeMedial"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="L_ToeLateral"><apply>true</apply><weight>1</weight></IKMarkerTask>
        <IKMarkerTask name="Sacral"><apply>true</apply><weight>1</weight></IKMarkerTask>
      </objects>
      <groups />
    </IKTaskSet>
    <marker_file>../../../shared/data/tka-grand-challenge-DM/experimental_data/motion_analysis/DM_ngait_og1_new.trc</marker_file>
    <report_errors>true</report_errors>
    <output_motion_file>DM_ngait_og1_ik.mot</output_motion_file>
    <results_directory>results</results_directory>
    <locked_coordinates>knee_add_r knee_rot_r knee_tx_r knee_ty_r knee_tz_r pf_flex_r pf_rot_r pf_tilt_r pf_tx_r pf_ty_r pf_tz_r pf_l_r3 pf_l_tx pf_l_ty</locked_coordinates>
  </InverseKinematicsTool>
</OpenSimDocument>
